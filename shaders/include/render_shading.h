// The BTF renderer's fragment code, shared by btf_mesh.frag (compressed material on a mesh),
// btf_tiled.frag (tile set on a mesh), btf_texture_space.frag (forced local directions) and the
// deferred resolve (render_resolve.h) and its profile variants: locates the view once and each light once,
// combines the lights first — per view v and component k, β'_vk = Σ_lights I_l Σ_j w_lj β_{v,l_j,k}
// with the light's RGB intensity I_l, so one coefficient vector per colour channel — then fetches
// each of the 3 views' packed mean + eigen-texture layers once and sums with the view weights
// (paper eq. 5 and 6; the same sums as light by light, in another order). Point lights fall off
// with 1/r²; light below the horizon gives 0. Under the cosine light blend (the default) the
// weight table holds BTF / cos θ_j and the light's true cosine multiplies I_l (docs/rendering.md,
// "Light blend"). Output: linear HDR radiance.
//
// Written for lavapipe, which runs both sides of every branch under a mask, turns private arrays
// with dynamic indices into per-lane memory accesses, and leaves a loop only when no lane wants
// another iteration (each iteration costs about as much as a few fetches): the per-light results
// live in four named registers chosen by selects; lights and coefficient groups are loops with
// uniform trip counts; a group's 3 layer fetches and the 3 light directions are unrolled (the
// last group re-reads a layer with coefficients 0 when 3(C + 1) is not a multiple of 12); with
// an explicit level (tile set) the views of weight 0 are skipped by a per-lane loop count.
#ifndef VKBTF_RENDER_SHADING_H
#define VKBTF_RENDER_SHADING_H
#include "render_interface.h"
#include "render_locate.h"
#include "render_tiling.h"
#include "render_lod.h"
layout(set = 0, binding = VKBTF_RENDER_BINDING_LAYERS) uniform sampler2DArray layers[VKBTF_RENDER_MAX_LAYER_IMAGES];
layout(set = 0, binding = VKBTF_RENDER_BINDING_WEIGHTS) uniform usamplerBuffer weights;
layout(set = 0, binding = VKBTF_RENDER_BINDING_VIEW_GEOMETRY) uniform samplerBuffer view_geometry;
layout(set = 0, binding = VKBTF_RENDER_BINDING_VIEW_LOOKUP) uniform usampler2DArray view_lookup;
layout(set = 0, binding = VKBTF_RENDER_BINDING_LIGHT_GEOMETRY) uniform samplerBuffer light_geometry;
layout(set = 0, binding = VKBTF_RENDER_BINDING_LIGHT_LOOKUP) uniform usampler2DArray light_lookup;
layout(set = 0, binding = VKBTF_RENDER_BINDING_FRAME) uniform Frame { RenderFrame frame; };
layout(location = 0) out vec4 out_color;
#ifndef VKBTF_SHADING_FROM_GBUFFER
// The forward passes: the vertex stage's varyings.
layout(location = 0) in vec2 in_uv;
layout(location = 1) in vec3 in_view;
layout(location = 2) in vec3 in_light[VKBTF_RENDER_MAX_LIGHTS];
vec3 vkbtf_light_vector(int i) { return in_light[i]; }
#else
// The deferred resolve (btf_resolve.frag) defines it from the G-buffer.
vec3 vkbtf_light_vector(int i);
#endif

// How layers are fetched is fixed per shader (VKBTF_FETCH_* defined before this include):
// IMPLICIT: implicit derivatives (a compressed material: `coord` is the continuous uv itself);
//   the fetches stay in uniform control flow (all 3 views are fetched);
// LEVEL0: level 0 texels (texture space);
// LOD: textureLod at the level of the continuous tiling coordinate's derivatives, computed once
//   per fragment (tile set: the atlas coordinate jumps at tile borders). On lavapipe this costs
//   less than textureGrad (per-fetch derivative work), and it lets a fragment skip the views of
//   weight 0 (outside the view hull).
float fetch_lod;

vec4 fetch_from(sampler2DArray image, vec2 coord, int layer) {
  vec3 p = vec3(coord, float(layer));
#if defined(VKBTF_FETCH_IMPLICIT)
  return texture(image, p);
#elif defined(VKBTF_FETCH_LEVEL0)
  return textureLod(image, p, 0.0);
#else
  return textureLod(image, p, fetch_lod);
#endif
}

// The layer split (RenderFrame.layer_split): the images and K as specialisation constants; K = 0
// reads it from the frame block. Pipelines of materials that fit one image keep the default 1.
layout(constant_id = VKBTF_RENDER_CONSTANT_LAYER_IMAGES) const int kLayerImages = 1;
layout(constant_id = VKBTF_RENDER_CONSTANT_LAYERS_PER_IMAGE) const int kSpecPerImage = 0;

// Layer k of `view` (0 <= k < layers per view): layer view·K + k % K of image k / K. The image
// index depends on k and the frame block only, never on the located view, so the branch below is
// uniform over a draw; the images are indexed by constants only (arrays of samplers may not be
// indexed dynamically without shaderSampledImageArrayDynamicIndexing, which lavapipe lacks). With
// one image the branches are removed when the pipeline is specialised (kLayerImages = 1); with K a
// constant too (the deferred resolve) every branch folds and each fetch reads one image.
#define VKBTF_FETCH_IMAGE(i) \
  if (i < kLayerImages && image == i) r = fetch_from(layers[i], coord, layer);
vec4 fetch_layer(vec2 coord, int view, int k) {
  int per_image = kSpecPerImage > 0 ? kSpecPerImage : int(frame.layer_split.x);
  if (kLayerImages == 1) return fetch_from(layers[0], coord, view * per_image + k);
  int image = k / per_image;
  int layer = view * per_image + (k - image * per_image);
  vec4 r = vec4(0.0);
  VKBTF_FETCH_IMAGE(0) VKBTF_FETCH_IMAGE(1) VKBTF_FETCH_IMAGE(2) VKBTF_FETCH_IMAGE(3)
  VKBTF_FETCH_IMAGE(4) VKBTF_FETCH_IMAGE(5) VKBTF_FETCH_IMAGE(6) VKBTF_FETCH_IMAGE(7)
  VKBTF_FETCH_IMAGE(8) VKBTF_FETCH_IMAGE(9) VKBTF_FETCH_IMAGE(10) VKBTF_FETCH_IMAGE(11)
  VKBTF_FETCH_IMAGE(12) VKBTF_FETCH_IMAGE(13) VKBTF_FETCH_IMAGE(14) VKBTF_FETCH_IMAGE(15)
  return r;
}
#if VKBTF_RENDER_MAX_LAYER_IMAGES != 16
#error "fetch_layer names every layer image"
#endif

// How many of the 3 view weights matter: the trailing zeros are skipped (a clamp onto a hull edge
// gives (1 - s, s, 0)); adding 0 · x would not change the sum.
int used_weights(vec3 w) { return w.z > 0.0 ? 3 : (w.y > 0.0 ? 2 : 1); }

// Located lights: the 3 light directions and, per direction j, w_j · I (column j of the mat3).
ivec3 light_id0, light_id1, light_id2, light_id3;
mat3 light_w0, light_w1, light_w2, light_w3;

void store_light(int i, ivec3 id, mat3 w) {
  if (i == 0) { light_id0 = id; light_w0 = w; }
  if (i == 1) { light_id1 = id; light_w1 = w; }
  if (i == 2) { light_id2 = id; light_w2 = w; }
  if (i == 3) { light_id3 = id; light_w3 = w; }
}

void load_light(int i, out ivec3 id, out mat3 w) {
  id = i == 0 ? light_id0 : (i == 1 ? light_id1 : (i == 2 ? light_id2 : light_id3));
  w = i == 0 ? light_w0 : (i == 1 ? light_w1 : (i == 2 ? light_w2 : light_w3));
}

// Whether some light reaches the fragment (above the horizon, intensity not 0): where none does
// the combined coefficients are all 0, so the radiance is exactly 0 without fetching anything.
bool any_light = false;

// Locates every light (intensity 0 below the horizon) into the registers above.
void locate_lights(int count) {
  for (int i = 0; i < count; ++i) {
    vec3 lv = vkbtf_light_vector(i);
    vec3 intensity = frame.light_radiance[i].rgb;
    if (uint(frame.light_radiance[i].w) == VKBTF_LIGHT_POINT) intensity /= max(dot(lv, lv), 1e-20);
    vec3 l = normalize(lv);
    // The cosine blend (view_set.w = 1) interpolates the reflectance (its weight table holds
    // BTF / cos θ_j) and applies the true cosine here, fading to 0 at the horizon; the paper's
    // blend interpolates the stored values. Light below the horizon contributes 0 either way.
    intensity *= frame.view_set.w != 0u ? max(l.z, 0.0) : (l.z > 0.0 ? 1.0 : 0.0);
    any_light = any_light || intensity != vec3(0.0);
    ivec3 id;
    vec3 w;
    vkbtf_locate(light_geometry, light_lookup, ivec3(frame.light_set.xyz), l, id, w);
    store_light(i, id, mat3(w.x * intensity, w.y * intensity, w.z * intensity));
  }
}

// Per-channel coefficients of coefficient group g (components 4g .. 4g+3, component 0 = the mean
// with coefficient 1) of `view`, summed over the located lights: column c = channel c.
mat4x3 light_coefficients(int view, int g, int count) {
  int L = int(frame.material.y), q = int(frame.material.w);
  vec4 cr = vec4(0.0), cg = vec4(0.0), cb = vec4(0.0);
  for (int i = 0; i < count; ++i) {
    ivec3 id;
    mat3 w;
    load_light(i, id, w);
    for (int j = 0; j < 3; ++j) {  // unrolled: a loop of 2 or 3 steps costs more here than a fetch of weight 0
      uvec4 t = texelFetch(weights, int(frame.light_set.w) + (view * L + id[j]) * ((q + 1) / 2) + g / 2);
      uvec2 h = (g & 1) == 0 ? t.xy : t.zw;
      vec4 beta = vec4(unpackHalf2x16(h.x), unpackHalf2x16(h.y));
      cr += w[j].r * beta;
      cg += w[j].g * beta;
      cb += w[j].b * beta;
    }
  }
  return transpose(mat3x4(cr, cg, cb));  // column k: component k's (R, G, B) coefficients
}

// C when the pipeline was built for one component count (the deferred resolve), else 0: the
// generic code below reads C from the frame block.
layout(constant_id = VKBTF_RENDER_CONSTANT_COMPONENTS) const int kSpecComponents = 0;
const int kC = kSpecComponents > 0 ? kSpecComponents : 1;
const int kPerView = (3 * (kC + 1) + 3) / 4;
const int kGroups = (kC + 4) / 4;

// The light-combined coefficients of every group of a view when C is known (below): one weight
// texel (8 halves, 2 groups) per light direction.
mat4x3 spec_coefficients[kGroups];
void combine_lights_specialised(int view, int count) {
  const int kTexels = (kGroups + 1) / 2;
  int L = int(frame.material.y);
  vec4 cr[kGroups], cg[kGroups], cb[kGroups];
  for (int g = 0; g < kGroups; ++g) cr[g] = cg[g] = cb[g] = vec4(0.0);
  for (int i = 0; i < count; ++i) {
    ivec3 id;
    mat3 w;
    load_light(i, id, w);
    for (int j = 0; j < 3; ++j)
      for (int t = 0; t < kTexels; ++t) {
        uvec4 u = texelFetch(weights, int(frame.light_set.w) + (view * L + id[j]) * kTexels + t);
        for (int half_pair = 0; half_pair < 2; ++half_pair) {
          int g = 2 * t + half_pair;
          if (g < kGroups) {
            uvec2 h = half_pair == 0 ? u.xy : u.zw;
            vec4 beta = vec4(unpackHalf2x16(h.x), unpackHalf2x16(h.y));
            cr[g] += w[j].r * beta;
            cg[g] += w[j].g * beta;
            cb[g] += w[j].b * beta;
          }
        }
      }
  }
  for (int g = 0; g < kGroups; ++g) spec_coefficients[g] = transpose(mat3x4(cr[g], cg[g], cb[g]));
}

// C known when the pipeline is built: exactly ⌈3(C+1)/4⌉ layer fetches a view, every scalar of a
// layer paired with its own component's coefficient (the loops unroll; all indices are constants).
vec3 view_radiance_specialised(int view, vec2 coord, int count) {
  combine_lights_specialised(view, count);
  vec3 acc = vec3(0.0);
  for (int k = 0; k < kPerView; ++k) {
    vec4 t = fetch_layer(coord, view, k);
    for (int i = 0; i < 4; ++i) {
      int s = 4 * k + i, comp = s / 3, ch = s % 3;
      if (comp <= kC) acc[ch] += spec_coefficients[comp / 4][comp % 4][ch] * t[i];
    }
  }
  return acc;
}

// One view reconstructed under the combined coefficients: mean + Σ_k β'_k E_k per channel. Group
// g's 12 scalars (4 components × RGB) fill layers 3g, 3g+1, 3g+2; the last group may be shorter.
vec3 view_radiance(int view, vec2 coord, int count) {
  if (kSpecComponents > 0) return view_radiance_specialised(view, coord, count);
  int per_view = int(frame.material.z), q = int(frame.material.w);
  vec3 acc = vec3(0.0);
  for (int g = 0; g < q; ++g) {
    mat4x3 c = light_coefficients(view, g, count);
    // The group's 3 layers, unrolled: the last group of a view may have fewer (then the extra fetch
    // reads a neighbouring layer with coefficients 0); on lavapipe a loop of 1 to 3 steps costs more.
    int layer = 3 * g;
    vec4 a = fetch_layer(coord, view, layer);
    vec4 b = fetch_layer(coord, view, min(layer + 1, per_view - 1));
    vec4 d = fetch_layer(coord, view, min(layer + 2, per_view - 1));
    // Scalar s of the group is component s / 3, channel s % 3: layer a = (0R 0G 0B 1R), b = (1G 1B 2R 2G), d = (2B 3R 3G 3B).
    acc.r += c[0].r * a.x + c[1].r * a.w + c[2].r * b.z + c[3].r * d.y;
    acc.g += c[0].g * a.y + c[1].g * b.x + c[2].g * b.w + c[3].g * d.z;
    acc.b += c[0].b * a.z + c[1].b * b.y + c[2].b * d.x + c[3].b * d.w;
  }
  return acc;
}

// The benchmark's profile (btf_resolve_profile_*.frag) stops after one part: VKBTF_PROFILE_LOCATE after
// locating (output: the weights and indices, so nothing is optimised away), VKBTF_PROFILE_COEFFICIENTS
// after combining the lights' coefficients (no layer fetches).
vec3 shade(vec3 v, vec2 coord, int count) {
  locate_lights(count);
  ivec3 view_id;
  vec3 view_w;
  vkbtf_locate(view_geometry, view_lookup, ivec3(frame.view_set.xyz), v, view_id, view_w);
  vec3 radiance = vec3(0.0);
#if defined(VKBTF_PROFILE_LOCATE)
  radiance = view_w * vec3(view_id) + light_w0 * vec3(light_id0) + vec3(coord, 0.0);
#elif defined(VKBTF_PROFILE_COEFFICIENTS)
  int views = any_light ? used_weights(view_w) : 0;  // the views of the full shader, without their layers
  for (int i = 0; i < views; ++i) {
    float wi = i == 0 ? view_w.x : (i == 1 ? view_w.y : view_w.z);
    int v = i == 0 ? view_id.x : (i == 1 ? view_id.y : view_id.z);
    if (kSpecComponents > 0) {
      combine_lights_specialised(v, count);
      for (int g = 0; g < kGroups; ++g) radiance += wi * (spec_coefficients[g] * vec4(1.0));
    } else {
      for (int g = 0; g < int(frame.material.w); ++g) radiance += wi * (light_coefficients(v, g, count) * vec4(1.0));
    }
  }
  radiance += vec3(coord, 0.0);
#elif defined(VKBTF_FETCH_IMPLICIT)
  for (int i = 0; i < 3; ++i) radiance += view_w[i] * view_radiance(view_id[i], coord, count);
#else
  // A per-lane count: a block of fragments that no light reaches leaves the loop at once.
  int views = any_light ? used_weights(view_w) : 0;
  for (int i = 0; i < views; ++i) {
    float wi = i == 0 ? view_w.x : (i == 1 ? view_w.y : view_w.z);
    radiance += wi * view_radiance(i == 0 ? view_id.x : (i == 1 ? view_id.y : view_id.z), coord, count);
  }
#endif
  return radiance;
}

// The radiance at material uv `uv` (mesh mode: a tile set's uv is mapped through the hashed
// tiling) seen from local direction `view`, with fetch_lod already set.
vec3 vkbtf_shade_uv(vec2 uv, vec3 view) {
  bool texture_space = frame.counts.y == VKBTF_RENDER_MODE_TEXTURE_SPACE;
  bool tile_set = frame.counts.z == VKBTF_MATERIAL_TILE_SET;
  vec2 coord = uv;
  if (!texture_space && tile_set) {
    // uv 1 spans one atlas width (4T texels) of the infinite hashed tiling.
    coord = vkbtf_atlas_coordinate(uv * float(frame.tiling.z), int(frame.tiling.x), frame.tiling.y);
  }
  return shade(normalize(view), coord, int(frame.counts.x));
}

#ifndef VKBTF_SHADING_FROM_GBUFFER
void vkbtf_btf_main() {
  fetch_lod = vkbtf_uv_lod(in_uv, textureSize(layers[0], 0).xy);
  out_color = vec4(vkbtf_shade_uv(in_uv, in_view), 1.0);
}
#endif

#endif
