// `vkbtf render` with its defaults on meshes of any size and place: the camera frames the bounds
// (the covered pixels' bounding box lies inside the image with a margin, the coverage in a band),
// the default light lights what the camera sees (a plane facing the glTF front included), PNG
// output has a neutral background (or a transparent one), EXR output has an alpha (coverage)
// channel, and the coverage, bounds and camera are reported, with warnings when the mesh covers
// no pixel, under 1 % or the whole image.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>

#include <ImfRgbaFile.h>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "io/image_io.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

namespace {

// A .gltf with an external .bin: quads (two triangles each) with UVs, scaled by `scale` about the
// origin and moved by `offset` through a node transform.
void write_quads_gltf(const fs::path& path, const std::vector<std::array<glm::vec3, 4>>& quads, double scale,
                      glm::dvec3 offset) {
  std::vector<float> data;
  for (const auto& q : quads)
    for (int i = 0; i < 4; ++i) data.insert(data.end(), {q[i].x, q[i].y, q[i].z});
  const std::size_t positions_bytes = data.size() * 4;
  for (std::size_t q = 0; q < quads.size(); ++q) data.insert(data.end(), {0, 1, 1, 1, 1, 0, 0, 0});
  std::vector<std::uint32_t> indices;
  for (std::uint32_t q = 0; q < quads.size(); ++q)
    indices.insert(indices.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
  std::vector<unsigned char> bin(data.size() * 4 + indices.size() * 4);
  std::memcpy(bin.data(), data.data(), data.size() * 4);
  std::memcpy(bin.data() + data.size() * 4, indices.data(), indices.size() * 4);
  test::write_bytes(path.parent_path() / (path.stem().string() + ".bin"), bin);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& q : quads)
    for (const auto& p : q) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const std::size_t n = quads.size() * 4;
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"translation", {offset.x, offset.y, offset.z}}, {"scale", {scale, scale, scale}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}}}}}}},
      {"buffers", {{{"uri", path.stem().string() + ".bin"}, {"byteLength", bin.size()}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions_bytes}},
        {{"buffer", 0}, {"byteOffset", positions_bytes}, {"byteLength", n * 8}},
        {{"buffer", 0}, {"byteOffset", data.size() * 4}, {"byteLength", indices.size() * 4}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", n},
         {"type", "VEC3"},
         {"min", {lo.x, lo.y, lo.z}},
         {"max", {hi.x, hi.y, hi.z}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC2"}},
        {{"bufferView", 2}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}}}}};
  std::ofstream(path) << j.dump(1);
}

// A unit cube's six faces, counter-clockwise seen from outside, centred at the origin.
std::vector<std::array<glm::vec3, 4>> cube_faces() {
  std::vector<std::array<glm::vec3, 4>> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (const float s : {-0.5f, 0.5f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = s;
      u[(axis + 1) % 3] = 0.5f;
      v[(axis + 2) % 3] = 0.5f;
      if (s < 0) std::swap(u, v);
      faces.push_back({n - u - v, n + u - v, n + u + v, n - u + v});
    }
  return faces;
}

std::vector<float> read_alpha(const fs::path& exr) {
  Imf::RgbaInputFile file(exr.c_str());
  const Imath::Box2i dw = file.dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<Imf::Rgba> px(static_cast<std::size_t>(w) * h);
  file.setFrameBuffer(px.data() - dw.min.x - dw.min.y * w, 1, w);
  file.readPixels(dw.min.y, dw.max.y);
  std::vector<float> a(px.size());
  for (std::size_t i = 0; i < px.size(); ++i) a[i] = px[i].a;
  return a;
}

struct Covered {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  double share = 0;
};

Covered covered_box(const std::vector<float>& alpha, int w, int h) {
  Covered c;
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (alpha[static_cast<std::size_t>(y) * w + x] > 0.5f) {
        ++n;
        c.x0 = std::min(c.x0, x), c.y0 = std::min(c.y0, y), c.x1 = std::max(c.x1, x), c.y1 = std::max(c.y1, y);
      }
  c.share = double(n) / (double(w) * h);
  return c;
}

}  // namespace

TEST_CASE("cli render: the default camera frames a mesh of any size and place", "[cli][render][gpu][framing]") {
  test::ScratchDir dir("cli-render-framing");
  const auto mat = test::make_compressed_material(dir / "m.exr", "leather", 16, test13(), 3, Storage::Half);
  struct Case {
    double scale;
    glm::dvec3 offset;
  };
  for (const Case& c :
       {Case{0.1, {0, 0, 0}}, Case{1.0, {3, -2, 7}}, Case{1000.0, {0, 0, 0}}, Case{0.17, {-40, 12, 3}}}) {
    const fs::path mesh = dir / "cube.gltf", out = dir / "cube.exr", report = dir / "cube.json";
    write_quads_gltf(mesh, cube_faces(), c.scale, c.offset);
    const auto r = run_cli({"render", "--material", mat.string(), "--mesh", mesh.string(), "--size", "160x120",
                            "--report", report.string(), "--out", out.string()});
    INFO("scale " << c.scale << " offset " << c.offset.x << ", " << c.offset.y << ", " << c.offset.z << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("warning") == std::string::npos);
    CHECK(r.err.find("coverage") != std::string::npos);
    const std::vector<float> alpha = read_alpha(out);
    REQUIRE(alpha.size() == 160u * 120u);
    const Covered box = covered_box(alpha, 160, 120);
    INFO("covered " << box.share * 100 << " %, box " << box.x0 << ".." << box.x1 << " x " << box.y0 << ".." << box.y1);
    // Inside the frame with a margin, neither a speck nor a close-up.
    CHECK(box.x0 >= 8);
    CHECK(box.x1 <= 151);
    CHECK(box.y0 >= 6);
    CHECK(box.y1 <= 113);
    CHECK(box.share >= 0.08);
    CHECK(box.share <= 0.5);
    // The report states the same coverage, the bounds and the fitted camera.
    std::ifstream in(report);
    const nlohmann::json j = nlohmann::json::parse(in);
    CHECK(std::abs(j["coverage"].get<double>() - box.share) < 1e-9);
    CHECK(std::abs(j["bounds"]["center"][0].get<double>() - c.offset.x) <= 1e-5 * (1 + std::abs(c.offset.x)));
    CHECK(std::abs(j["bounds"]["radius"].get<double>() - c.scale * std::sqrt(3.0) / 2) <= 1e-5 * c.scale);
    CHECK(j["camera"]["azimuth_deg"].get<double>() == 300.0);
    // The default light lights the faces the camera sees.
    const Image img = read_image_file(out);
    double lit = 0;
    for (std::size_t t = 0; t < img.texels(); ++t)
      if (alpha[t] > 0.5f) lit += img.rgb[t * 3] + img.rgb[t * 3 + 1] + img.rgb[t * 3 + 2];
    CHECK(lit / (box.share * img.texels()) > 0.02);
  }
}

TEST_CASE("cli render: a single-sided plane facing the glTF front is lit, on a grey or transparent background",
          "[cli][render][gpu][framing]") {
  test::ScratchDir dir("cli-render-front");
  const auto mat = test::make_compressed_material(dir / "m.exr", "pebbles", 16, test13(), 3, Storage::Half);
  const fs::path mesh = dir / "plane.gltf";
  write_quads_gltf(mesh, {{glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)}}, 1.0,
                   {0, 0, 0});
  const auto r = run_cli({"-q", "render", "--material", mat.string(), "--mesh", mesh.string(), "--size", "96x96",
                          "--out", (dir / "plane.png").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());  // -q: no description, and no warning was due
  const Image png = read_image_file(dir / "plane.png");
  // The corner is the neutral grey background (linear 0.18), the centre the lit plane.
  CHECK(std::abs(png.at(0, 0)[0] - 0.18f) < 0.01f);
  CHECK(png.at(48, 48)[0] + png.at(48, 48)[1] + png.at(48, 48)[2] > 0.05f);
  // Black and transparent backgrounds.
  REQUIRE(run_cli({"-q", "render", "--material", mat.string(), "--mesh", mesh.string(), "--size", "96x96",
                   "--background", "black", "--out", (dir / "black.png").string()})
              .exit_code == 0);
  CHECK(read_image_file(dir / "black.png").at(0, 0)[0] == 0.0f);
  REQUIRE(run_cli({"-q", "render", "--material", mat.string(), "--mesh", mesh.string(), "--size", "96x96",
                   "--background", "transparent", "--out", (dir / "clear.png").string()})
              .exit_code == 0);
  const std::vector<unsigned char> bytes = test::read_bytes(dir / "clear.png");
  REQUIRE(bytes.size() > 26);
  CHECK(bytes[25] == 6);  // IHDR colour type 6: RGBA
  CHECK(run_cli({"render", "--material", mat.string(), "--background", "purple", "--out", (dir / "x.png").string()})
            .exit_code == 2);
}

TEST_CASE("cli render: warnings when the mesh covers no pixel, under 1 % or the whole image",
          "[cli][render][gpu][framing]") {
  test::ScratchDir dir("cli-render-warn");
  const auto mat = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 3, Storage::Half);
  const auto render = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "--material",     mat.string(),
                                     "--mesh", "builtin:sphere", "--size",
                                     "64x64",  "--out",          (dir / "w.exr").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args);
  };
  const auto none = render({"--target", "40,0,0"});
  CHECK(none.exit_code == 0);
  CHECK(none.err.find("covers no pixel") != std::string::npos);
  const auto far = render({"--camera", "300,25,30"});
  CHECK(far.err.find("under 1 %") != std::string::npos);
  const auto inside = render({"--camera", "300,25,1.2"});
  CHECK(inside.err.find("whole image") != std::string::npos);
  // The distance may be left to the fit: AZ,EL and AZ,EL,auto give the same image.
  REQUIRE(render({"--camera", "270,10"}).exit_code == 0);
  const Image a = read_image_file(dir / "w.exr");
  REQUIRE(render({"--camera", "270,10,auto"}).exit_code == 0);
  CHECK(read_image_file(dir / "w.exr").rgb == a.rgb);
  CHECK(render({"--camera", "270,10,near"}).exit_code == 2);
}

TEST_CASE("cli render: the loader's notes go to stderr and the report, and -q silences them",
          "[cli][render][gpu][framing]") {
  test::ScratchDir dir("cli-render-notes");
  const auto mat = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 3, Storage::Half);
  const fs::path mesh = dir / "plane.gltf", report = dir / "plane.json";
  write_quads_gltf(mesh, {{glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)}}, 1.0,
                   {0, 0, 0});
  nlohmann::json doc;
  std::ifstream(mesh) >> doc;
  doc["extensionsUsed"] = {"KHR_texture_transform"};
  doc["extensionsRequired"] = {"KHR_texture_transform"};
  std::ofstream(mesh) << doc.dump();
  const std::vector<std::string> args = {"render",
                                         "--material",
                                         mat.string(),
                                         "--mesh",
                                         mesh.string(),
                                         "--size",
                                         "48x48",
                                         "--report",
                                         report.string(),
                                         "--out",
                                         (dir / "plane.png").string()};
  const auto loud = run_cli(args);
  INFO(loud.err);
  REQUIRE(loud.exit_code == 0);
  CHECK(loud.err.find(mesh.string() + ": note: required extension KHR_texture_transform") != std::string::npos);
  nlohmann::json j;
  std::ifstream(report) >> j;
  REQUIRE(j["notes"].size() == 1);
  CHECK_THAT(j["notes"][0].get<std::string>(), Catch::Contains("KHR_texture_transform"));
  std::vector<std::string> quiet = args;
  quiet.insert(quiet.begin(), "-q");
  const auto q = run_cli(quiet);
  REQUIRE(q.exit_code == 0);
  CHECK(q.err.empty());
}
