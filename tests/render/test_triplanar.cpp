// The triplanar mapping in the renderer (render_triplanar.h, render_triplanar_weights.h): the
// blend weights (sum 1, the documented sharpness, the face of the normal's sign); on a plane facing
// +Y it renders what the UV path renders with the +Y face's UVs (compressed material and tile
// set, deferred and forward), and so under a turned node (the node rotation in the shaders); the
// six faces of a cube, each seen face-on under a light placed the same way in its frame, give the
// same image (one scale, no stretching or mirroring, each projection's own tangent frame); on a sphere the face boundary shows no seam where a box
// mapping (one projection per triangle, the UV path) shows one; the physical uv scale of a
// triplanar mesh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gpu/gpu_test_context.hpp"
#include "io/mesh_builtin.hpp"
#include "io/mesh_triplanar.hpp"
#include "render/headless.hpp"
#include "render/material_gpu.hpp"
#include "render/physical_scale.hpp"
#include "render_test_support.hpp"
#include "small_tile_set.hpp"
#include "render_triplanar_weights.h"
#include "support.hpp"

using namespace vkbtf;
using namespace vkbtf::render;
using gpu_interface::vkbtf_triplanar_face;
using gpu_interface::vkbtf_triplanar_weights;

namespace {

using Shading = SceneParams::Shading;

// The UV mesh a box mapping gives: each triangle its face's projection (box_face of its face
// normal), a vertex copied once per face it is used by, tangents from those UVs.
Mesh box_mapped(const Mesh& m) {
  Mesh out;
  out.name = m.name + " box-mapped";
  std::vector<std::uint32_t> copy(m.vertex_count() * 6, std::numeric_limits<std::uint32_t>::max());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                     c = m.positions[m.indices[t + 2]];
    const int face = box_face(glm::cross(b - a, c - a));
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[t + k];
      std::uint32_t& slot = copy[std::size_t{v} * 6 + static_cast<std::size_t>(face)];
      if (slot == std::numeric_limits<std::uint32_t>::max()) {
        slot = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(m.positions[v]);
        out.normals.push_back(m.normals[v]);
        out.uvs.push_back(box_uv(m.positions[v], face));
      }
      out.indices.push_back(slot);
    }
  }
  generate_tangents(out);
  return out;
}

// A cube [−1, 1]³, 4 vertices per face with the face's normal, in its own space (triplanar).
Mesh triplanar_cube() {
  Mesh m;
  m.name = "cube";
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const float sign = f % 2 == 0 ? 1.0f : -1.0f;
    glm::vec3 n(0), a(0), b(0);
    n[axis] = sign;
    a[(axis + 1) % 3] = 1;
    b = glm::cross(n, a);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m.positions.push_back(n + c.x * a + c.y * b);
      m.normals.push_back(n);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  apply_triplanar_mapping(m);
  return m;
}

// A 96 × 96 view from 3 units at (azimuth, elevation) with the material scaled and turned.
SceneParams near_view(double azimuth, double elevation, float uv_scale, float uv_rotate_deg) {
  SceneParams s;
  s.width = s.height = 96;
  s.camera.azimuth_deg = azimuth;
  s.camera.elevation_deg = elevation;
  s.camera.distance = 3;
  s.uv_scale = uv_scale;
  s.uv_rotate_deg = uv_rotate_deg;
  return s;
}

// The UV-mapped and the triplanar mesh render the same image, to 1e-4 of its mean (float rounding).
void check_same_image(const gpu::Context& ctx, const MaterialGpu& m, const Mesh& uv, const Mesh& tri, SceneParams s,
                      Shading shading) {
  s.shading = shading;
  const Image a = render_mesh_image(ctx, m, uv, s);
  const Image b = render_mesh_image(ctx, m, tri, s);
  const double mean = test::mean_value(a);
  REQUIRE(mean > 1e-3);
  CHECK(test::max_abs_difference(a, b) <= 1e-4 * mean);
}

double mean_abs(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double s = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) s += std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
  return s / (3.0 * (x1 - x0) * (y1 - y0));
}

}  // namespace

TEST_CASE("triplanar weights: sum 1, one axis within 34° of it, 1/2 on the 45° line, the face of the sign",
          "[render]") {
  using glm::vec3;
  CHECK(vkbtf_triplanar_weights(vec3(0, 1, 0)) == vec3(0, 1, 0));
  CHECK(vkbtf_triplanar_weights(vec3(0, -3, 0)) == vec3(0, 1, 0));  // the length does not matter
  CHECK(vkbtf_triplanar_weights(vec3(0)) == vec3(0, 1, 0));         // a zero normal: +Y alone
  const auto at = [](double deg) {
    const double r = deg * 3.14159265358979323846 / 180.0;
    return vkbtf_triplanar_weights(vec3(float(std::cos(r)), float(std::sin(r)), 0));
  };
  CHECK(at(30) == vec3(1, 0, 0));
  CHECK(at(34) == vec3(1, 0, 0));  // the minor weight 0.0068 is below the cut
  CHECK(at(35).y > 0.01f);
  CHECK(at(35).y < 0.02f);
  CHECK(at(45).x == Approx(0.5));
  CHECK(at(45).y == Approx(0.5));
  const vec3 diagonal = vkbtf_triplanar_weights(vec3(-1, 1, 1));
  for (int a = 0; a < 3; ++a) CHECK(diagonal[a] == Approx(1.0 / 3.0));
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  for (int i = 0; i < 2000; ++i) {
    const vec3 n(g(rng), g(rng), g(rng));
    const vec3 w = vkbtf_triplanar_weights(n);
    CAPTURE(n.x, n.y, n.z);
    CHECK(w.x + w.y + w.z == Approx(1).epsilon(1e-6));
    for (int a = 0; a < 3; ++a) {
      CHECK((w[a] == 0.0f || w[a] >= float(VKBTF_TRIPLANAR_CUT)));
      // The axis of the largest |n_a| has the largest weight; an axis with |n_a| ≤ δ|n| has none.
      if (std::abs(n[a]) <= float(VKBTF_TRIPLANAR_DELTA) * glm::length(n)) CHECK(w[a] == 0.0f);
    }
    const int major = std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z) ? 0
                      : std::abs(n.y) >= std::abs(n.z)                                 ? 1
                                                                                       : 2;
    CHECK(w[major] >= std::max({w.x, w.y, w.z}));
    // Projection a shows the face of n_a's sign, the face box_face gives a normal along that axis.
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 along(0);
      along[a] = n[a];
      CHECK(vkbtf_triplanar_face(n, a) == (n[a] == 0.0f ? 2 * a : box_face(along)));
    }
  }
}

TEST_CASE("triplanar render: a plane facing +Y renders as the UV path with the +Y face's UVs", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("triplanar_plane");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const CompressedBtf file(path);
  const MaterialGpu compressed = MaterialGpu::from_compressed(ctx, file);
  Mesh uv = make_builtin_mesh("plane", 8);
  for (std::size_t i = 0; i < uv.vertex_count(); ++i) uv.uvs[i] = box_uv(uv.positions[i], 2);
  uv.tangents.clear();
  generate_tangents(uv);
  Mesh tri = make_builtin_mesh("plane", 8);
  apply_triplanar_mapping(tri);
  SceneParams s = near_view(20, 55, 0.7f, 30);
  s.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(120, 40), glm::vec3(1.0f, 0.9f, 0.8f)},
              Light{LightType::Point, glm::vec3(0.5f, 1.5f, -0.5f), glm::vec3(2.0f)}};
  SECTION("compressed material, deferred") { check_same_image(ctx, compressed, uv, tri, s, Shading::Deferred); }
  SECTION("compressed material, forward") { check_same_image(ctx, compressed, uv, tri, s, Shading::Forward); }
  SECTION("tile set, deferred and forward") {
    const synth::TileSet tiles = test::make_small_tile_set(path, dir / "t.exr");
    const MaterialGpu tile_set = MaterialGpu::from_tile_set(ctx, tiles);
    check_same_image(ctx, tile_set, uv, tri, s, Shading::Deferred);
    check_same_image(ctx, tile_set, uv, tri, s, Shading::Forward);
  }
}

TEST_CASE("triplanar render: a plane under a turned node renders as the UV path with the node's +Y UVs",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("triplanar_turned");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const MaterialGpu m = MaterialGpu::from_compressed(ctx, CompressedBtf(path));
  // The node: 50° about +X, then 30° about +Y (the node's +Y normal ends up facing the camera).
  const glm::dmat3 turn = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 1, 0)) *
                                     glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::dvec3(1, 0, 0)));
  const Mesh node = make_builtin_mesh("plane", 8);
  Mesh uv = node, tri = node;
  apply_triplanar_mapping(tri);
  const NodeFrame frame = node_frame(turn);
  for (std::size_t i = 0; i < node.vertex_count(); ++i) {
    uv.positions[i] = tri.positions[i] = glm::vec3(turn * glm::dvec3(node.positions[i]));
    uv.normals[i] = tri.normals[i] = glm::vec3(turn * glm::dvec3(node.normals[i]));
    uv.uvs[i] = box_uv(node.positions[i], 2);
    tri.node_rotations[i] = frame.rotation;
  }
  uv.tangents.clear();
  generate_tangents(uv);
  SceneParams s = near_view(270, 30, 0.8f, -20);
  s.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(200, 50), glm::vec3(1.0f)}};
  for (const Shading shading : {Shading::Deferred, Shading::Forward}) check_same_image(ctx, m, uv, tri, s, shading);
}

TEST_CASE("triplanar render: each face of a cube seen face-on gives the same image (scale, no stretch, no mirror)",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("triplanar_cube_render");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const MaterialGpu m = MaterialGpu::from_compressed(ctx, CompressedBtf(path));
  const Mesh cube = triplanar_cube();
  // Per face: the camera on the face's axis (azimuth, elevation) and the face's tangent frame T
  // (increasing u) and B (decreasing v) from the table. The camera's image right is T and up B,
  // except from below (camera up −Z), where the image is turned by 180°.
  struct Face {
    double azimuth, elevation;
    glm::vec3 n, t, b;
  };
  const Face faces[6] = {{0, 0, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {180, 0, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {0, 90, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {0, -90, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                         {270, 0, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {90, 0, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  std::vector<Image> images;
  for (int f = 0; f < 6; ++f) {
    SceneParams s;
    s.width = s.height = 64;
    s.camera.azimuth_deg = faces[f].azimuth;
    s.camera.elevation_deg = faces[f].elevation;
    s.camera.distance = 4;
    s.uv_scale = 0.6f;
    // A light off the normal towards the face's +u and +y: the image shows whether T and B are right.
    s.lights = {Light{LightType::Directional, glm::normalize(faces[f].n + 0.6f * faces[f].t + 0.4f * faces[f].b),
                      glm::vec3(1.0f)}};
    Image img = render_mesh_image(ctx, m, cube, s);
    if (f == 3) {  // from below: turned by 180°
      Image turned = img;
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
          std::copy_n(img.at(img.width - 1 - x, img.height - 1 - y), 3, turned.at(x, y));
      img = turned;
    }
    images.push_back(img);
  }
  const double mean = test::mean_value(images[4]);
  REQUIRE(mean > 1e-3);
  for (int f = 0; f < 6; ++f) {
    CAPTURE(f);
    // The face's inner 70 % (the face covers about 90 % of the image).
    CHECK(mean_abs(images[f], images[4], 10, 10, 54, 54) <= 1e-4 * mean);
  }
  // A mirrored or turned material would differ: the +Z face against its own mirror image.
  Image mirrored = images[4];
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) std::copy_n(images[4].at(63 - x, y), 3, mirrored.at(x, y));
  CHECK(mean_abs(mirrored, images[4], 10, 10, 54, 54) > 0.05 * mean);
}

TEST_CASE("triplanar render: on a sphere the 45° face boundary has no seam where the box mapping has one",
          "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("triplanar_sphere");
  const auto path = test::make_compressed_material(dir / "m.exr", "leather", 32, test13(), 5, Storage::Half);
  const MaterialGpu m = MaterialGpu::from_compressed(ctx, CompressedBtf(path));
  const Mesh sphere = make_builtin_mesh("sphere", 96);
  Mesh tri = sphere;
  apply_triplanar_mapping(tri);
  SceneParams s;
  s.width = s.height = 128;
  s.camera.azimuth_deg = 45;  // the boundary between the +X and −Z faces: the image's middle column
  s.camera.elevation_deg = 0;
  s.camera.distance = 3;
  s.uv_scale = 0.25f;  // magnified: texels several pixels wide, so neighbouring pixels differ little
  s.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(45, 20), glm::vec3(1.0f)}};
  const Image box = render_mesh_image(ctx, m, box_mapped(sphere), s);
  const Image blend = render_mesh_image(ctx, m, tri, s);
  // Mean |difference| of horizontal neighbours in the columns pair (x, x + 1), rows 44 .. 83.
  const auto jump = [](const Image& img, int x) {
    double sum = 0;
    for (int y = 44; y < 84; ++y)
      for (int c = 0; c < 3; ++c) sum += std::abs(double(img.at(x + 1, y)[c]) - double(img.at(x, y)[c]));
    return sum / (40.0 * 3);
  };
  // The boundary lies between columns 63 and 64; away from it, columns 40 .. 50 and 77 .. 87.
  double box_away = 0, blend_away = 0;
  for (int x : {40, 45, 50, 77, 82, 87}) box_away += jump(box, x) / 6, blend_away += jump(blend, x) / 6;
  const double box_seam = jump(box, 63), blend_seam = jump(blend, 63);
  CAPTURE(box_away, box_seam, blend_away, blend_seam);
  REQUIRE(test::mean_value(blend) > 1e-3);
  CHECK(box_seam > 3 * box_away);      // the box mapping's seam
  CHECK(blend_seam < 2 * blend_away);  // the blend: no larger a step than elsewhere
  CHECK(blend_seam < 0.5 * box_seam);
}

TEST_CASE("triplanar: a mesh's metres per uv unit is its node scale (1 uv unit per unit of node space)", "[render]") {
  Mesh m = make_builtin_mesh("sphere", 16);
  apply_triplanar_mapping(m);
  CHECK(mesh_metres_per_uv(m) == Approx(1).epsilon(1e-9));
  for (glm::vec3& p : m.positions) p *= 2.5f;  // a node scaled by 2.5
  CHECK(mesh_metres_per_uv(m) == Approx(2.5).epsilon(1e-6));
}
