// The generator's per-texel computations, written once in the common subset of GLSL and C++/GLM:
// the compute shaders include it after defining gen_fetch_height/attr/direct/bounce/indirect and
// the push block `p`;
// the CPU reference includes it inside a struct that defines the same members. Positions are
// absolute (column, row) texel coordinates; directions are in the sample frame (x right, y up,
// z normal), so one unit of height moves a ray by (x/z, -y/z) in (column, row).
#ifndef VKBTF_GENERATOR_KERNELS_H
#define VKBTF_GENERATOR_KERNELS_H

#define GEN_PI 3.14159265f

// A bilinear lookup: lattice index of the lower corner and the weights of the upper neighbours.
struct GenCell {
  ivec2 index;
  vec2 frac;
};

GenCell gen_cell(vec2 pos, ivec4 frame) {
  vec2 c = pos - vec2(0.5f, 0.5f);
  vec2 fl = floor(c);
  GenCell cell;
  cell.index = ivec2(int(fl.x) - frame.x, int(fl.y) - frame.y);
  cell.frac = c - fl;
  return cell;
}

int gen_index(ivec2 i, ivec4 frame) {
  int x = clamp(i.x, 0, frame.z - 1);
  int y = clamp(i.y, 0, frame.w - 1);
  return y * frame.z + x;
}

float gen_height_at(vec2 pos) {
  GenCell c = gen_cell(pos, p.lattice);
  float h00 = gen_fetch_height(gen_index(c.index, p.lattice));
  float h10 = gen_fetch_height(gen_index(c.index + ivec2(1, 0), p.lattice));
  float h01 = gen_fetch_height(gen_index(c.index + ivec2(0, 1), p.lattice));
  float h11 = gen_fetch_height(gen_index(c.index + ivec2(1, 1), p.lattice));
  return mix(mix(h00, h10, c.frac.x), mix(h01, h11, c.frac.x), c.frac.y);
}

vec4 gen_attr_cell(GenCell c, int k) {
  vec4 a00 = gen_fetch_attr(3 * gen_index(c.index, p.lattice) + k);
  vec4 a10 = gen_fetch_attr(3 * gen_index(c.index + ivec2(1, 0), p.lattice) + k);
  vec4 a01 = gen_fetch_attr(3 * gen_index(c.index + ivec2(0, 1), p.lattice) + k);
  vec4 a11 = gen_fetch_attr(3 * gen_index(c.index + ivec2(1, 1), p.lattice) + k);
  return mix(mix(a00, a10, c.frac.x), mix(a01, a11, c.frac.x), c.frac.y);
}

// The first intersection of the view ray through the reference-plane point of output texel
// `texel` with the height field: march down from the top in p.image.z steps, bisect, interpolate.
GenHit gen_hit(ivec2 texel) {
  vec2 start = vec2(float(texel.x) + 0.5f, float(texel.y) + 0.5f);
  vec2 slope = vec2(p.dir.x / p.dir.z, -p.dir.y / p.dir.z);
  int n = p.image.z;
  float top = p.params.x;
  float za = top;
  float fa = top - gen_height_at(start + slope * top);
  float zb = 0.0f;
  float fb = 0.0f;
  for (int k = 1; k <= n; ++k) {
    float z = top * float(n - k) / float(n);
    float f = z - gen_height_at(start + slope * z);
    if (f <= 0.0f) {
      zb = z;
      fb = f;
      break;
    }
    za = z;
    fa = f;
  }
  for (int it = 0; it < 6; ++it) {
    float zm = 0.5f * (za + zb);
    float fm = zm - gen_height_at(start + slope * zm);
    if (fm <= 0.0f) {
      zb = zm;
      fb = fm;
    } else {
      za = zm;
      fa = fm;
    }
  }
  float zh = za + (zb - za) * (fa / max(fa - fb, 1e-20f));
  vec2 q = start + slope * zh;
  GenCell c = gen_cell(q, p.lattice);
  vec4 tangent_alpha = gen_attr_cell(c, 2);
  vec3 normal = normalize(vec3(gen_attr_cell(c, 1)));
  vec3 t = vec3(tangent_alpha.x, tangent_alpha.y, 0.0f);
  t = t - normal * dot(t, normal);
  if (dot(t, t) < 1e-12f) t = vec3(1.0f, 0.0f, 0.0f) - normal * normal.x;
  t = normalize(t);
  GenHit hit;
  hit.albedo_ks = gen_attr_cell(c, 0);
  hit.normal_u = vec4(normal, q.x);
  hit.tangent_r = vec4(t, q.y);
  hit.lobe = vec4(tangent_alpha.z, tangent_alpha.w, zh, max(dot(normal, vec3(p.dir)), 0.1f));
  return hit;
}

// Point-lamp light visibility at direct-grid point g: the smallest clearance of the ray towards the light
// (started p.params.y above the surface) over the height field, scaled to [0, 1] by that softness.
float gen_shadow_point(ivec2 g) {
  ivec2 a = g + ivec2(p.grid.x, p.grid.y);
  vec2 start = vec2(float(a.x) + 0.5f, float(a.y) + 0.5f);
  float soft = p.params.y;
  float z0 = gen_fetch_height(gen_index(a - ivec2(p.lattice.x, p.lattice.y), p.lattice)) + soft;
  float horizontal = sqrt(p.dir.x * p.dir.x + p.dir.y * p.dir.y);
  float top = p.params.x;
  if (horizontal < 1e-6f || z0 >= top) return 1.0f;
  vec2 dir2 = vec2(p.dir.x / horizontal, -p.dir.y / horizontal);
  float rise = p.dir.z / horizontal;
  float step = p.params.z;
  int n = min(int(ceil((top - z0) / (rise * step))), 8192);
  float clearance = soft;
  for (int k = 1; k <= n; ++k) {
    float s = step * float(k);
    clearance = min(clearance, z0 + rise * s - gen_height_at(start + dir2 * s));
    if (clearance <= 0.0f) break;
  }
  return clamp(clearance / soft, 0.0f, 1.0f);
}

// Light visibility of a lamp disc of angular radius atan(p.params.w) at direct-grid point g: the
// ray towards the disc's centre starts p.params.y above the surface; at each step the clearance c
// of the surface below it, seen from the start, is t = c·sin²θ / (s·tan r) disc radii off the ray
// (s the horizontal distance). The smallest t over the march, through the smooth edge profile
// 1/2 + t(3 − t²)/4 on [−1, 1], is the visible fraction: penumbrae widen with the occluder's distance.
// The march ends where the disc's lowest rim (rise p.dir.w per texel) clears every height.
float gen_lamp_visibility(ivec2 g) {
  ivec2 a = g + ivec2(p.grid.x, p.grid.y);
  vec2 start = vec2(float(a.x) + 0.5f, float(a.y) + 0.5f);
  float z0 = gen_fetch_height(gen_index(a - ivec2(p.lattice.x, p.lattice.y), p.lattice)) + p.params.y;
  float horizontal = sqrt(p.dir.x * p.dir.x + p.dir.y * p.dir.y);
  float top = p.params.x;
  if (horizontal < 1e-6f || z0 >= top) return 1.0f;
  vec2 dir2 = vec2(p.dir.x / horizontal, -p.dir.y / horizontal);
  float rise = p.dir.z / horizontal;
  float scale = horizontal * horizontal / p.params.w;
  float step = p.params.z;
  int n = min(int(ceil((top - z0) / (p.dir.w * step))), 8192);
  float t = 1.0f;
  for (int k = 1; k <= n; ++k) {
    float s = step * float(k);
    float c = z0 + rise * s - gen_height_at(start + dir2 * s);
    t = min(t, c * scale / s);
    if (t <= -1.0f) break;
  }
  t = clamp(t, -1.0f, 1.0f);
  return 0.5f + 0.25f * t * (3.0f - t * t);
}

// What the direct light leaves at direct-grid point g: vec4(albedo · max(0, n·l) · visibility,
// visibility), i.e. π × the diffuse radiance it reflects, and the light's visibility.
vec4 gen_direct_point(ivec2 g) {
  float vis = p.params.w > 0.0f ? gen_lamp_visibility(g) : gen_shadow_point(g);
  ivec2 a = g + ivec2(p.grid.x, p.grid.y);
  int li = gen_index(a - ivec2(p.lattice.x, p.lattice.y), p.lattice);
  float nl = max(dot(vec3(gen_fetch_attr(3 * li + 1)), vec3(p.dir)), 0.0f);
  return vec4(vec3(gen_fetch_attr(3 * li)) * (nl * vis), vis);
}

// The direct store of one light (starting at element `base`) interpolated at a position.
vec4 gen_direct_at(vec2 pos, int base) {
  GenCell c = gen_cell(pos, p.grid);
  vec4 s00 = gen_fetch_direct(base + gen_index(c.index, p.grid));
  vec4 s10 = gen_fetch_direct(base + gen_index(c.index + ivec2(1, 0), p.grid));
  vec4 s01 = gen_fetch_direct(base + gen_index(c.index + ivec2(0, 1), p.grid));
  vec4 s11 = gen_fetch_direct(base + gen_index(c.index + ivec2(1, 1), p.grid));
  return mix(mix(s00, s10, c.frac.x), mix(s01, s11, c.frac.x), c.frac.y);
}

// The shadow (light visibility) of one light at a position.
float gen_shadow_at(vec2 pos, int base) { return gen_direct_at(pos, base).w; }

// Bounce ray k of receiver-grid point r (light-independent): ray k of p.lights.z fixed
// cosine-distributed directions about the point's normal (a Fibonacci spiral: sin²θ = (k + ½)/K,
// φ = k · golden angle), started p.bounce.w above the surface and marched in p.params.z steps for
// at most p.bounce.z texels horizontally. vec4(hit column, hit row, 1, distance) where it meets the
// surface (bisected like gen_hit), vec4(start, 0, 0) where it escapes (above every height or
// beyond the reach), which the surround lights.
vec4 gen_bounce_ray(ivec2 r, int k) {
  ivec2 a = r + ivec2(p.receivers.x, p.receivers.y);
  vec2 start = vec2(float(a.x) + 0.5f, float(a.y) + 0.5f);
  int li = gen_index(a - ivec2(p.lattice.x, p.lattice.y), p.lattice);
  vec3 n = vec3(gen_fetch_attr(3 * li + 1));
  vec3 helper = n.x * n.x < 0.81f ? vec3(1.0f, 0.0f, 0.0f) : vec3(0.0f, 1.0f, 0.0f);
  vec3 t = normalize(cross(helper, n));
  vec3 b = cross(n, t);
  float u = (float(k) + 0.5f) / float(p.lights.z);
  float sin_t = sqrt(u);
  float phi = 2.39996323f * float(k);
  vec3 w = t * (sin_t * cos(phi)) + b * (sin_t * sin(phi)) + n * sqrt(1.0f - u);
  vec4 escaped = vec4(start, 0.0f, 0.0f);
  float horizontal = sqrt(w.x * w.x + w.y * w.y);
  if (horizontal < 1e-6f) return escaped;
  vec2 dir2 = vec2(w.x / horizontal, -w.y / horizontal);
  float rise = w.z / horizontal;
  float top = p.params.x;
  float step = p.params.z;
  float z0 = gen_fetch_height(li) + p.bounce.w;
  int n_steps = int(ceil(p.bounce.z / step));
  float sa = 0.0f;
  float fa = p.bounce.w;
  for (int i = 1; i <= n_steps; ++i) {
    float s = step * float(i);
    float z = z0 + rise * s;
    if (z > top) return escaped;
    float f = z - gen_height_at(start + dir2 * s);
    if (f <= 0.0f) {
      float sb = s;
      float fb = f;
      for (int it = 0; it < 6; ++it) {
        float sm = 0.5f * (sa + sb);
        float fm = z0 + rise * sm - gen_height_at(start + dir2 * sm);
        if (fm <= 0.0f) {
          sb = sm;
          fb = fm;
        } else {
          sa = sm;
          fa = fm;
        }
      }
      float sh = sa + (sb - sa) * (fa / max(fa - fb, 1e-20f));
      return vec4(start + dir2 * sh, 1.0f, sh);
    }
    sa = s;
    fa = f;
  }
  return escaped;
}

// Indirect irradiance at receiver-grid point r under one light (direct store at `base`): the
// cosine-weighted mean over the bounce rays of the irradiance they bring, π × the diffuse radiance
// at each hit, i.e. the direct store's albedo · E_d there, and the surround irradiance p.bounce.x
// for each escaped ray. vec4(irradiance RGB, escaped fraction).
vec4 gen_indirect_point(ivec2 r, int base) {
  int rays = p.lights.z;
  int first = (r.y * p.receivers.z + r.x) * rays;
  vec3 sum = vec3(0.0f);
  float escaped = 0.0f;
  for (int k = 0; k < rays; ++k) {
    vec4 ray = gen_fetch_bounce(first + k);
    if (ray.z > 0.5f) {
      sum += vec3(gen_direct_at(vec2(ray.x, ray.y), base));
    } else {
      escaped += 1.0f;
    }
  }
  float inv = 1.0f / float(rays);
  return vec4(sum * inv + vec3(p.bounce.x * escaped * inv), escaped * inv);
}

// The indirect store of one light (starting at element `base`) interpolated at a position.
vec4 gen_indirect_at(vec2 pos, int base) {
  GenCell c = gen_cell(pos, p.receivers);
  vec4 s00 = gen_fetch_indirect(base + gen_index(c.index, p.receivers));
  vec4 s10 = gen_fetch_indirect(base + gen_index(c.index + ivec2(1, 0), p.receivers));
  vec4 s01 = gen_fetch_indirect(base + gen_index(c.index + ivec2(0, 1), p.receivers));
  vec4 s11 = gen_fetch_indirect(base + gen_index(c.index + ivec2(1, 1), p.receivers));
  return mix(mix(s00, s10, c.frac.x), mix(s01, s11, c.frac.x), c.frac.y);
}

// The diffuse radiance the indirect irradiance E_i leaves at a hit: albedo/π · E_i.
vec3 gen_shade_indirect(GenHit hit, vec3 irradiance) { return vec3(hit.albedo_ks) * irradiance * (1.0f / GEN_PI); }

// Radiance per unit normal-incidence irradiance: (albedo/π + Ward lobe) · max(0, n·l) · shadow.
vec3 gen_shade(GenHit hit, vec3 v, vec3 l, float shadow) {
  vec3 n = vec3(hit.normal_u);
  float nl = dot(n, l);
  if (nl <= 0.0f || shadow <= 0.0f) return vec3(0.0f);
  vec3 value = vec3(hit.albedo_ks) * (nl / GEN_PI);
  float ks = hit.albedo_ks.w;
  vec3 h = normalize(v + l);
  float hn = dot(h, n);
  if (ks > 0.0f && hn > 1e-4f) {
    vec3 t = vec3(hit.tangent_r);
    float ht = dot(h, t) / hit.lobe.x;
    float hb = dot(h, cross(n, t)) / hit.lobe.y;
    float e = (ht * ht + hb * hb) / (hn * hn);
    value += vec3(ks * exp(-e) * sqrt(nl / hit.lobe.w) / (4.0f * GEN_PI * hit.lobe.x * hit.lobe.y));
  }
  return value * shadow;
}

#endif
