// The BTF renderer's fragment code, shared by btf_mesh.frag (compressed material on a mesh),
// btf_tiled.frag (tile set on a mesh), btf_texture_space.frag (forced local directions) and the
// deferred resolve (render_resolve.h) and its profile variants: locates the view once, then makes
// ONE pass over the draw's light list (RenderFrame.lights, up to VKBTF_RENDER_MAX_LIGHTS): each
// light's local vector is computed here from the shading frame (the interpolated rows of world →
// local and the world position), the light is located and its coefficients are added for the 3
// located views at once — per view v and component k, β'_vk = Σ_lights I_l Σ_j w_lj β_{v,l_j,k}
// with the light's RGB intensity I_l, so one coefficient vector per colour channel — then each of
// the 3 views' packed mean + eigen-texture layers is fetched once and summed with the view
// weights (paper eq. 5 and 6; the same sums as light by light, in another order). Point lights
// fall off with 1/r²; light below the horizon gives 0. Under the cosine light blend (the default)
// the weight table holds BTF / cos θ_j and the light's true cosine multiplies I_l
// (docs/rendering.md, "Light blend").
// A resolve built for 1 to 4 lights keeps the located lights and combines each view's
// coefficients on its own ("kept lights" below). Output: linear HDR radiance.
//
// Written for lavapipe, which runs both sides of every branch under a mask, turns private arrays
// with dynamic indices into per-lane memory accesses, and leaves a loop only when no lane wants
// another iteration (each iteration costs about as much as a few fetches): the lights are a loop
// with a uniform trip count, and each light's locate and weight fetches sit in a loop of 0 or 1
// steps per lane, so a block of fragments that the light does not reach (below its horizon)
// skips them; the coefficients live in arrays indexed by constants only (the loops over views,
// light directions and weight texels unroll); each of the 3 views sits in a loop of 0 or 1 steps
// per lane (its index a constant, never a select among the 3 views' coefficients), skipping the
// views of weight 0 and, where no light reaches the fragment, every view (no layer fetch). When C is a specialisation constant
// (the deferred resolve, RendererOptions::specialised_components) all coefficient groups are
// combined in one pass over the lights and each view fetches exactly ⌈3(C+1)/4⌉ layers; the
// generic code (C from the frame block) combines the 2 groups of one weight texel per pass over
// the lights (one pass for C ≤ 7), 3 layer fetches a group.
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
#if !defined(VKBTF_SHADING_FROM_GBUFFER) && !defined(VKBTF_SHADING_TRIPLANAR)
// The forward passes: the vertex stage's varyings (render_interface.h; the triplanar pass has its
// own, render_triplanar.h).
layout(location = VKBTF_RENDER_VARYING_UV) in vec2 in_uv;
layout(location = VKBTF_RENDER_VARYING_POSITION) in vec3 in_position;
layout(location = VKBTF_RENDER_VARYING_FRAME_X) in vec3 in_frame_x;
layout(location = VKBTF_RENDER_VARYING_FRAME_Y) in vec3 in_frame_y;
layout(location = VKBTF_RENDER_VARYING_FRAME_Z) in vec3 in_frame_z;
#endif

// The shading point, set from the varyings or (the deferred resolve) the G-buffer: its world
// position and the rows of the world → local matrix.
vec3 point_position, frame_x, frame_y, frame_z;

vec3 to_local(vec3 d) { return vec3(dot(frame_x, d), dot(frame_y, d), dot(frame_z, d)); }
// Towards the camera (camera_position.w = 1: a position; 0: a direction), unnormalised.
vec3 view_vector() { return to_local(frame.camera_position.xyz - frame.camera_position.w * point_position); }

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

// Light i's RGB intensity at the fragment with the blend's cosine factor (0 below the horizon),
// and its unit local direction `l`. The vector towards the light (vector.w = 1: a point light's
// position; 0: a direction) is taken in the world, so a point light's r² is the true squared
// distance whatever the length of the interpolated frame rows.
vec3 light_intensity(int i, out vec3 l) {
  vec4 lw = frame.lights[i].vector;
  vec3 d = lw.xyz - lw.w * point_position;
  vec3 intensity = frame.lights[i].radiance.rgb;
  if (lw.w != 0.0) intensity /= max(dot(d, d), 1e-20);
  l = normalize(to_local(d));
  // The cosine blend (view_set.w = 1) interpolates the reflectance (its weight table holds
  // BTF / cos θ_j) and applies the true cosine here, fading to 0 at the horizon; the paper's
  // blend interpolates the stored values. Light below the horizon contributes 0 either way.
  return intensity * (frame.view_set.w != 0u ? max(l.z, 0.0) : (l.z > 0.0 ? 1.0 : 0.0));
}

// C when the pipeline was built for one component count (the deferred resolve), else 0: the
// generic code below reads C from the frame block.
layout(constant_id = VKBTF_RENDER_CONSTANT_COMPONENTS) const int kSpecComponents = 0;
const int kC = kSpecComponents > 0 ? kSpecComponents : 1;
const int kPerView = (3 * (kC + 1) + 3) / 4;
const int kGroups = (kC + 4) / 4;
// Coefficient groups combined in one pass over the lights (a chunk): all of them when C is a
// constant, else the 2 groups of one weight texel (a pass per texel).
const int kChunk = kSpecComponents > 0 ? kGroups : 2;
const int kChunkTexels = (kChunk + 1) / 2;

// The located view: 3 view directions and their weights.
ivec3 view_id;
vec3 view_w;
// Whether some light reaches the fragment (above the horizon, intensity not 0): where none does
// the combined coefficients are all 0, so the radiance is exactly 0 without fetching any layer.
bool any_light = false;
// The chunk's light-combined coefficients for located view 0, 1, 2: group g, column k = component
// 4g + k's (R, G, B).
mat4x3 coef0[kChunk], coef1[kChunk], coef2[kChunk];

vec4 half_pair(uvec4 t, int pair) {
  uvec2 h = pair == 0 ? t.xy : t.zw;
  return vec4(unpackHalf2x16(h.x), unpackHalf2x16(h.y));
}

// One pass over the lights: sums the coefficients of the chunk's groups (weight texels
// first_texel .. first_texel + kChunkTexels - 1 of each (view, light direction)) for the 3
// located views into coef0..2.
void combine_lights(int first_texel, int count) {
  int L = int(frame.material.y);
  int texels = kSpecComponents > 0 ? kChunkTexels : (int(frame.material.w) + 1) / 2;
  vec4 r0[kChunk], g0[kChunk], b0[kChunk], r1[kChunk], g1[kChunk], b1[kChunk], r2[kChunk], g2[kChunk], b2[kChunk];
  for (int g = 0; g < kChunk; ++g) r0[g] = g0[g] = b0[g] = r1[g] = g1[g] = b1[g] = r2[g] = g2[g] = b2[g] = vec4(0.0);
  ivec3 view_first = ivec3(int(frame.light_set.w) + first_texel) + view_id * (L * texels);
  for (int i = 0; i < count; ++i) {
    vec3 l;
    vec3 intensity = light_intensity(i, l);
    // A per-lane count of 0 or 1: a block of fragments that this light does not reach skips its
    // locate and weight fetches.
    int lit = intensity != vec3(0.0) ? 1 : 0;
    for (int step = 0; step < lit; ++step) {
      any_light = true;
      ivec3 id;
      vec3 w;
      vkbtf_locate(light_geometry, light_lookup, ivec3(frame.light_set.xyz), l, id, w);
      for (int j = 0; j < 3; ++j) {  // unrolled, as the loops below
        vec3 wi = w[j] * intensity;
#if defined(VKBTF_PROFILE_LOCATE)
        r0[0] += vec4(wi * float(id[j]), 0.0);  // keeps the locates; no weight fetch
#else
        ivec3 first = view_first + id[j] * texels;
        for (int t = 0; t < kChunkTexels; ++t) {
          uvec4 u0 = texelFetch(weights, first.x + t);
          uvec4 u1 = texelFetch(weights, first.y + t);
          uvec4 u2 = texelFetch(weights, first.z + t);
          for (int pair = 0; pair < 2; ++pair) {
            int g = 2 * t + pair;
            if (g < kChunk) {
              vec4 beta0 = half_pair(u0, pair), beta1 = half_pair(u1, pair), beta2 = half_pair(u2, pair);
              r0[g] += wi.r * beta0; g0[g] += wi.g * beta0; b0[g] += wi.b * beta0;
              r1[g] += wi.r * beta1; g1[g] += wi.g * beta1; b1[g] += wi.b * beta1;
              r2[g] += wi.r * beta2; g2[g] += wi.g * beta2; b2[g] += wi.b * beta2;
            }
          }
        }
#endif
      }
    }
  }
  for (int g = 0; g < kChunk; ++g) {
    coef0[g] = transpose(mat3x4(r0[g], g0[g], b0[g]));
    coef1[g] = transpose(mat3x4(r1[g], g1[g], b1[g]));
    coef2[g] = transpose(mat3x4(r2[g], g2[g], b2[g]));
  }
}

// Group g of the chunk's coefficients of located view `vi` (0, 1, 2; g a constant).
mat4x3 chunk_coefficients(int vi, int g) { return vi == 0 ? coef0[g] : (vi == 1 ? coef1[g] : coef2[g]); }

// C known when the pipeline is built: exactly ⌈3(C+1)/4⌉ layer fetches a view, every scalar of a
// layer paired with its own component's coefficient (the loops unroll; all indices are constants).
vec3 view_radiance_specialised(int vi, int view, vec2 coord) {
  vec3 acc = vec3(0.0);
  for (int k = 0; k < kPerView; ++k) {
    vec4 t = fetch_layer(coord, view, k);
    for (int i = 0; i < 4; ++i) {
      int s = 4 * k + i, comp = s / 3, ch = s % 3;
      if (comp <= kC) acc[ch] += chunk_coefficients(vi, comp / 4)[comp % 4][ch] * t[i];
    }
  }
  return acc;
}

// The generic code: chunk `c` (groups 2c and 2c + 1 if below ceil((C+1)/4)) of one view
// reconstructed under the combined coefficients, Σ_k β'_k E_k per channel (the mean is component
// 0). Group g's 12 scalars (4 components × RGB) fill layers 3g, 3g+1, 3g+2; the last group may be
// shorter (then the extra fetch reads a neighbouring layer with coefficients 0).
vec3 view_radiance_chunk(int vi, int view, vec2 coord, int c) {
  int per_view = int(frame.material.z), q = int(frame.material.w);
  vec3 acc = vec3(0.0);
  for (int h = 0; h < kChunk; ++h) {  // unrolled; the condition is uniform over the draw
    int g = 2 * c + h;
    if (g < q) {
      mat4x3 cf = chunk_coefficients(vi, h);
      // The group's 3 layers, unrolled: on lavapipe a loop of 1 to 3 steps costs more.
      int layer = 3 * g;
      vec4 a = fetch_layer(coord, view, layer);
      vec4 b = fetch_layer(coord, view, min(layer + 1, per_view - 1));
      vec4 d = fetch_layer(coord, view, min(layer + 2, per_view - 1));
      // Scalar s of the group is component s / 3, channel s % 3: layer a = (0R 0G 0B 1R), b = (1G 1B 2R 2G), d = (2B 3R 3G 3B).
      acc.r += cf[0].r * a.x + cf[1].r * a.w + cf[2].r * b.z + cf[3].r * d.y;
      acc.g += cf[0].g * a.y + cf[1].g * b.x + cf[2].g * b.w + cf[3].g * d.z;
      acc.b += cf[0].b * a.z + cf[1].b * b.y + cf[2].b * d.x + cf[3].b * d.w;
    }
  }
  return acc;
}

vec3 view_radiance(int vi, int view, vec2 coord, int c) {
  if (kSpecComponents > 0) return view_radiance_specialised(vi, view, coord);
  return view_radiance_chunk(vi, view, coord, c);
}

// A pipeline built for a small light count (the deferred resolve with 1 to
// VKBTF_RENDER_MAX_SPECIALISED_LIGHTS lights, RenderFrame.counts.x equal to it): the lights are
// located once and kept, then each view that matters combines its own coefficients over them and
// fetches its layers, so one view's coefficients are live at a time instead of the 3 views' of
// the one-pass order (fewer values kept across the fetches; the sums are the same).
layout(constant_id = VKBTF_RENDER_CONSTANT_LIGHTS) const int kSpecLights = 0;
const bool kLightsSpecialised = kSpecLights > 0 && kSpecComponents > 0;
const int kKeptLights = kSpecLights > 0 ? kSpecLights : 1;
ivec3 kept_light_id[kKeptLights];
mat3 kept_light_w[kKeptLights];  // column j: light direction j's weight times the light's intensity
int kept_light_lit[kKeptLights];

void locate_kept_lights() {
  for (int i = 0; i < kKeptLights; ++i) {  // unrolled: kept_light_* are indexed by constants
    vec3 l;
    vec3 intensity = light_intensity(i, l);
    kept_light_lit[i] = intensity != vec3(0.0) ? 1 : 0;
    kept_light_id[i] = ivec3(0);
    kept_light_w[i] = mat3(0.0);
    for (int step = 0; step < kept_light_lit[i]; ++step) {
      any_light = true;
      ivec3 id;
      vec3 w;
      vkbtf_locate(light_geometry, light_lookup, ivec3(frame.light_set.xyz), l, id, w);
      kept_light_id[i] = id;
      kept_light_w[i] = mat3(w.x * intensity, w.y * intensity, w.z * intensity);
    }
  }
}

// Located view `view`'s coefficients over the kept lights, into coef0 (all kGroups groups).
void combine_kept_lights(int view) {
  int L = int(frame.material.y);
  vec4 r[kChunk], g[kChunk], b[kChunk];
  for (int k = 0; k < kChunk; ++k) r[k] = g[k] = b[k] = vec4(0.0);
  int view_first = int(frame.light_set.w) + view * (L * kChunkTexels);
  for (int i = 0; i < kKeptLights; ++i) {
    for (int step = 0; step < kept_light_lit[i]; ++step) {
      for (int j = 0; j < 3; ++j) {
        vec3 wi = kept_light_w[i][j];
        int first = view_first + kept_light_id[i][j] * kChunkTexels;
        for (int t = 0; t < kChunkTexels; ++t) {
          uvec4 u = texelFetch(weights, first + t);
          for (int pair = 0; pair < 2; ++pair) {
            int k = 2 * t + pair;
            if (k < kChunk) {
              vec4 beta = half_pair(u, pair);
              r[k] += wi.r * beta; g[k] += wi.g * beta; b[k] += wi.b * beta;
            }
          }
        }
      }
    }
  }
  for (int k = 0; k < kChunk; ++k) coef0[k] = transpose(mat3x4(r[k], g[k], b[k]));
}

// Located view `view` of weight `w` under the kept lights (the profile variants stop as shade's do).
vec3 kept_lights_view(int view, float w, vec2 coord) {
#if defined(VKBTF_PROFILE_LOCATE)
  return vec3(0.0);
#else
  combine_kept_lights(view);
#if defined(VKBTF_PROFILE_COEFFICIENTS)
  vec3 sum = vec3(0.0);
  for (int k = 0; k < kChunk; ++k) sum += coef0[k] * vec4(1.0);
  return w * sum;
#else
  return w * view_radiance_specialised(0, view, coord);
#endif
#endif
}

vec3 shade_kept_lights(vec2 coord) {
  locate_kept_lights();
  int views = any_light ? used_weights(view_w) : 0;
  int n0 = views > 0 ? 1 : 0, n1 = views > 1 ? 1 : 0, n2 = views > 2 ? 1 : 0;
  vec3 radiance = vec3(0.0);
  for (int s = 0; s < n0; ++s) radiance += kept_lights_view(view_id.x, view_w.x, coord);
  for (int s = 0; s < n1; ++s) radiance += kept_lights_view(view_id.y, view_w.y, coord);
  for (int s = 0; s < n2; ++s) radiance += kept_lights_view(view_id.z, view_w.z, coord);
#if defined(VKBTF_PROFILE_LOCATE)
  radiance += view_w * vec3(view_id) + kept_light_w[0][0] * vec3(kept_light_id[0]);
#endif
#if defined(VKBTF_PROFILE_LOCATE) || defined(VKBTF_PROFILE_COEFFICIENTS)
  radiance += vec3(coord, 0.0);
#endif
  return radiance;
}

// The benchmark's profile (btf_resolve_profile_*.frag) stops after one part: VKBTF_PROFILE_LOCATE after
// locating (output: the weights and indices, so nothing is optimised away), VKBTF_PROFILE_COEFFICIENTS
// after combining the lights' coefficients (no layer fetches).
vec3 shade(vec2 coord, int count) {
  vkbtf_locate(view_geometry, view_lookup, ivec3(frame.view_set.xyz), normalize(view_vector()), view_id, view_w);
#if !defined(VKBTF_FETCH_IMPLICIT)
  if (kLightsSpecialised) return shade_kept_lights(coord);
#endif
  vec3 radiance = vec3(0.0);
  int chunks = kSpecComponents > 0 ? 1 : (int(frame.material.w) + 1) / 2;
  for (int c = 0; c < chunks; ++c) {
    combine_lights(c * kChunkTexels, count);
#if defined(VKBTF_PROFILE_LOCATE) || defined(VKBTF_PROFILE_COEFFICIENTS)
    vec3 sum = vec3(0.0);
    for (int g = 0; g < kChunk; ++g) sum += (coef0[g] + coef1[g] + coef2[g]) * vec4(1.0);
    radiance += sum + view_w * vec3(view_id);
#elif defined(VKBTF_FETCH_IMPLICIT)
    // Implicit derivatives: all 3 views in uniform control flow.
    for (int i = 0; i < 3; ++i) radiance += view_w[i] * view_radiance(i, view_id[i], coord, c);
#else
    // Each view in a loop of 0 or 1 steps per lane, so a block of fragments skips the views of
    // weight 0 (and every view where no light reaches it). The located view's index is a constant
    // in each, so its coefficients are read from coef0, coef1 or coef2 directly: a view loop with
    // a dynamic index selecting among them made the frame 3 x slower on lavapipe.
    int views = any_light ? used_weights(view_w) : 0;
    int n0 = views > 0 ? 1 : 0, n1 = views > 1 ? 1 : 0, n2 = views > 2 ? 1 : 0;
    for (int s = 0; s < n0; ++s) radiance += view_w.x * view_radiance(0, view_id.x, coord, c);
    for (int s = 0; s < n1; ++s) radiance += view_w.y * view_radiance(1, view_id.y, coord, c);
    for (int s = 0; s < n2; ++s) radiance += view_w.z * view_radiance(2, view_id.z, coord, c);
#endif
  }
#if defined(VKBTF_PROFILE_LOCATE) || defined(VKBTF_PROFILE_COEFFICIENTS)
  radiance += vec3(coord, 0.0);
#endif
  return radiance;
}

// The radiance at material uv `uv` (mesh mode: a tile set's uv is mapped through the hashed
// tiling), with the shading point (position, frame) and fetch_lod already set.
vec3 vkbtf_shade_uv(vec2 uv) {
  bool texture_space = frame.counts.y == VKBTF_RENDER_MODE_TEXTURE_SPACE;
  bool tile_set = frame.counts.z == VKBTF_MATERIAL_TILE_SET;
  vec2 coord = uv;
  if (!texture_space && tile_set) {
    // uv 1 spans one atlas width (4T texels) of the infinite hashed tiling.
    coord = vkbtf_atlas_coordinate(uv * float(frame.tiling.z), int(frame.tiling.x), frame.tiling.y);
  }
  return shade(coord, int(frame.counts.x));
}

#if !defined(VKBTF_SHADING_FROM_GBUFFER) && !defined(VKBTF_SHADING_TRIPLANAR)
void vkbtf_btf_main() {
  point_position = in_position;
  frame_x = in_frame_x;
  frame_y = in_frame_y;
  frame_z = in_frame_z;
  fetch_lod = vkbtf_uv_lod(in_uv, textureSize(layers[0], 0).xy);
  out_color = vec4(vkbtf_shade_uv(in_uv), 1.0);
}
#endif

#endif
