// `vkbtf generate-mesh` writes a vase .glb the loader reads back; `vkbtf render` draws it with
// its UVs and with --mapping triplanar (different images), and a .gltf without UVs renders.
#include <catch2/catch.hpp>

#include "io/gltf_mesh.hpp"
#include "io/gltf_writer.hpp"
#include "io/image_io.hpp"
#include "render/render_test_support.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace vkbtf;
using vkbtf::test::run_cli;

namespace {
// Pixels that differ from the top-left corner (the background).
std::size_t covered(const Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)[0] != img.at(0, 0)[0] || img.at(x, y)[1] != img.at(0, 0)[1]) ++n;
  return n;
}
}  // namespace

TEST_CASE("cli generate-mesh: a vase .glb that loads, bad output names are refused", "[cli]") {
  test::ScratchDir dir("cli-generate-mesh");
  const auto r = run_cli({"generate-mesh", "--out", (dir / "vase.glb").string(), "--around", "64", "--along", "32"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("3968 triangles"));
  const Mesh m = load_gltf_mesh(dir / "vase.glb");
  CHECK(m.triangle_count() == 2 * 64 * 32 - 2 * 64);
  const auto bad = run_cli({"generate-mesh", "--out", (dir / "vase.obj").string()});
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("vase.obj") && Catch::Contains(".glb"));
  CHECK(run_cli({"generate-mesh", "--out", (dir / "v.glb").string(), "--around", "2"}).exit_code == 2);
}

TEST_CASE("cli render: a generated .glb with its UVs and box-mapped, and a glTF without UVs", "[cli][render][gpu]") {
  test::ScratchDir dir("cli-render-gltf");
  const auto mat = test::make_compressed_material(dir / "m.exr", "knit", 16, test13(), 4, Storage::Half);
  REQUIRE(
      run_cli({"generate-mesh", "--out", (dir / "vase.glb").string(), "--around", "64", "--along", "48"}).exit_code ==
      0);
  std::vector<Image> images;
  for (const std::string mapping : {"auto", "triplanar"}) {
    const fs::path out = dir / (mapping + ".exr");
    const auto r =
        run_cli({"--quiet", "render", "--material", mat.string(), "--mesh", (dir / "vase.glb").string(), "--mapping",
                 mapping, "--size", "48x48", "--camera", "30,20,0.7", "--uv-scale", "20", "--out", out.string()});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    images.push_back(read_image_file(out));
    CHECK(covered(images.back()) > 100);
  }
  CHECK(images[0].rgb != images[1].rgb);

  test::GltfWriter g;  // a square facing +Z without UVs or normals
  const int pos = g.vec3({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
  g.mesh({{"POSITION", pos}}, g.u16({0, 1, 2, 0, 2, 3}));
  g.node({{"mesh", 0}});
  g.scene({0});
  g.write_gltf(dir / "square.gltf");
  const auto r =
      run_cli({"--quiet", "render", "--material", mat.string(), "--mesh", (dir / "square.gltf").string(), "--size",
               "32x32", "--camera", "270,10,3", "--light", "dir:270,30", "--out", (dir / "square.exr").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(covered(read_image_file(dir / "square.exr")) > 50);
}
