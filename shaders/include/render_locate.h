// GLSL port of the direction locate walk of engine/render/direction_lookup.cpp (documented in
// docs/rendering-geometry.md): start triangle from the lookup cubemap, exact eq. 6 weights, walk
// across the edge of the most negative weight, clamp to the hull outside it. The cubemap is bound
// as a 6-layer R32UI 2D array and the face texel is chosen here by the same rule as the CPU's
// cube_texel (major axis, ties to x then y), so GPU and CPU start from the same texel.
//
// Written for lavapipe, which runs both sides of every branch under a mask and leaves a loop only
// when no lane wants another iteration: the set's counts come from the uniform block (no header
// fetch), the vertex ids are the .w of the rows the walk already read, the hull clamp reads the
// edge's vertex ids from its owner texel (no re-fetch of the triangle), so a direction inside the
// hull costs 1 cubemap + 4 geometry fetches and the (always executed) hull code 2 more.
#ifndef VKBTF_RENDER_LOCATE_H
#define VKBTF_RENDER_LOCATE_H

// Layer (face) and texel of the cubemap for a direction: faces +X, -X, +Y, -Y, +Z, -Z.
ivec3 vkbtf_cube_texel(vec3 d, int n) {
  vec3 a = abs(d);
  int face;
  float ma, sc, tc;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= 0.0 ? 0 : 1; ma = a.x; sc = d.x >= 0.0 ? -d.z : d.z; tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y >= 0.0 ? 2 : 3; ma = a.y; sc = d.x; tc = d.y >= 0.0 ? d.z : -d.z;
  } else {
    face = d.z >= 0.0 ? 4 : 5; ma = a.z; sc = d.z >= 0.0 ? d.x : -d.x; tc = -d.y;
  }
  if (!(ma > 0.0)) return ivec3(n / 2, n / 2, 4);
  float s = 0.5 * (sc / ma + 1.0), t = 0.5 * (tc / ma + 1.0);
  int col = clamp(int(floor(s * float(n))), 0, n - 1);
  int row = clamp(int(floor(t * float(n))), 0, n - 1);
  return ivec3(col, row, face);
}

// The three direction indices in `vid` and their weights in `w` (>= 0, sum 1). `counts` is the
// set's (triangles T, hull edges H, cubemap face size N) as in its header texel. Outside the hull
// the result is (a, b, a) with weights (1 - s, s, 0) for the nearest hull edge a -> b.
void vkbtf_locate(samplerBuffer geo, usampler2DArray cube, ivec3 counts, vec3 dir, out ivec3 vid, out vec3 w) {
  vec2 p = dir.z >= 0.0 ? dir.xy / length(dir)
                        : (length(dir.xy) > 0.0 ? dir.xy / length(dir.xy) : vec2(0.0));
  int T = counts.x, H = counts.y;
  int t = int(texelFetch(cube, vkbtf_cube_texel(dir, counts.z), 0).r);
  int hull_k = -1;
  vec4 r0, r1, r2;
  for (int step = 0;; ++step) {
    int base = 1 + 4 * t;
    r0 = texelFetch(geo, base + 0);
    r1 = texelFetch(geo, base + 1);
    r2 = texelFetch(geo, base + 2);
    vec3 q = vec3(p, 1.0);
    w = vec3(dot(r0.xyz, q), dot(r1.xyz, q), dot(r2.xyz, q));
    int worst = (w.y < w.x) ? 1 : 0;
    if (w.z < w[worst]) worst = 2;
    if (w[worst] >= -1e-6 || step >= 16) break;
    int next = int(texelFetch(geo, base + 3)[worst]);
    if (next < 0) { hull_k = -1 - next; break; }
    t = next;
  }
  vid = ivec3(int(r0.w), int(r1.w), int(r2.w));
  w = max(w, vec3(0.0));
  w /= (w.x + w.y + w.z);
  // Outside the hull (hull_k >= 0): walk along the hull loop to the nearest edge, clamp onto it.
  // Lanes inside run it on edge 0 and discard the result.
  int k = max(hull_k, 0), heading = 0, hb = 1 + 4 * T;
  vec4 e;
  float s;
  for (int it = 0;; ++it) {
    e = texelFetch(geo, hb + 2 * k);
    vec2 ab = e.zw - e.xy;
    s = dot(p - e.xy, ab) / dot(ab, ab);
    if (hull_k < 0 || it >= 16) break;
    if (s < 0.0 && heading <= 0) { k = (k + H - 1) % H; heading = -1; }
    else if (s > 1.0 && heading >= 0) { k = (k + 1) % H; heading = 1; }
    else break;
  }
  if (hull_k >= 0) {
    vec4 owner = texelFetch(geo, hb + 2 * k + 1);  // (triangle, slot, vertex a, vertex b)
    s = clamp(s, 0.0, 1.0);
    vid = ivec3(int(owner.z), int(owner.w), int(owner.z));
    w = vec3(1.0 - s, s, 0.0);
  }
}

#endif
