// The material's physical size: a DFMF's ppmm becomes the texel size, which the compressed file
// keeps (optional attribute vkbtf.texel_size_mm; files without it read as unknown), and the uv
// scale that makes a texel cover that size on a mesh of known uv density; `vkbtf render` uses it
// when --uv-scale is not given.
#include <catch2/catch.hpp>

#include "btf/dfmf.hpp"
#include "btf/dfmf_builder.hpp"
#include "btf/generator/generator.hpp"
#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "io/image_io.hpp"
#include "io/mesh.hpp"
#include "render/physical_scale.hpp"
#include "render_test_support.hpp"
#include "synth/synthesize.hpp"
#include "synth/tileset_file.hpp"
#include "synth/tiling_output.hpp"
#include "small_tile_set.hpp"
#include "support.hpp"

using namespace vkbtf;

namespace {

// 2 × 2 texels, one view, two lights, k = 1 per channel, with the given ppmm.
test::DfmfSpec small_spec(float ppmm) {
  test::DfmfSpec d;
  d.ppmm = ppmm;
  d.views = {0.0f, 0.0f};
  d.lights = {0.0f, 0.0f, 0.5f, 0.0f};
  test::DfmfChannelSpec c;
  c.scalar = 4;
  c.k = 1;
  c.s = {1.0};
  c.u = {1.0, 0.5};
  c.sxv = {0.1, 0.2, 0.3, 0.4};
  d.channels = {c, c, c};
  return d;
}

// A 3 m × 3 m square in the XZ plane with uv 0 .. 1.5: 2 m per uv unit.
Mesh square() {
  Mesh m;
  m.name = "square";
  m.positions = {{0, 0, 0}, {3, 0, 0}, {3, 0, 3}, {0, 0, 3}};
  m.normals.assign(4, glm::vec3(0, 1, 0));
  m.uvs = {{0, 0}, {1.5f, 0}, {1.5f, 1.5f}, {0, 1.5f}};
  m.indices = {0, 2, 1, 0, 3, 2};
  return m;
}

// A source with a stated texel size around another source.
class SizedSource : public BtfSource {
 public:
  SizedSource(BtfSource& inner, double texel_size_mm) : inner_(inner), info_(inner.info()) {
    info_.texel_size_mm = texel_size_mm;
  }
  [[nodiscard]] const BtfInfo& info() const override { return info_; }
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override { return inner_.read_view(view); }

 private:
  BtfSource& inner_;
  BtfInfo info_;
};

}  // namespace

TEST_CASE("physical scale: uv density of a mesh and the uv scale of a texel size", "[render]") {
  const Mesh m = square();
  CHECK(render::mesh_metres_per_uv(m) == Approx(2.0).epsilon(1e-12));
  // 100 texels of 0.5 mm = 5 cm per material repeat; 2 m per uv unit → 40 repeats per uv unit.
  CHECK(render::physical_uv_scale(m, 0.5, 100) == Approx(40.0).epsilon(1e-12));
  Mesh flat = m;
  flat.uvs.assign(4, glm::vec2(0.25f));
  CHECK_THROWS_WITH(render::mesh_metres_per_uv(flat), Catch::Contains("square: no triangle with a non-zero uv area"));
  CHECK_THROWS(render::physical_uv_scale(m, 0.0, 100));
}

TEST_CASE("physical scale: a DFMF's ppmm survives compression as the texel size", "[render][compress]") {
  test::ScratchDir dir("physical_scale");
  test::write_bytes(dir / "with.btf", test::build_dfmf(small_spec(4.0f)));
  test::write_bytes(dir / "without.btf", test::build_dfmf(small_spec(0.0f)));
  DfmfSource with(dir / "with.btf"), without(dir / "without.btf");
  CHECK(with.info().texel_size_mm == 0.25);
  CHECK(without.info().texel_size_mm == 0.0);
  CompressOptions o;
  o.components = 1;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(with, o, dir / "with.exr");
  (void)compress_btf_to_file(without, o, dir / "without.exr");
  CHECK(CompressedBtf(dir / "with.exr").info().texel_size_mm == 0.25);
  CHECK(CompressedBtf(dir / "without.exr").info().texel_size_mm == 0.0);
}

TEST_CASE("physical scale: the texel size goes through synthesis and tiling", "[render][synth]") {
  test::ScratchDir dir("physical_scale_synth");
  GeneratedBtf btf(MaterialParams{"pebbles", 2, 32}, test13(), test13(), gpu::ComputeBackend::Cpu);
  SizedSource sized(btf, 0.125);
  CompressOptions o;
  o.components = 3;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(sized, o, dir / "m.exr");
  const synth::TileSet tiles = test::make_small_tile_set(dir / "m.exr", dir / "tiles.exr");
  CHECK(tiles.header().texel_size_mm == 0.125);
  (void)synth::write_tiling(tiles, 24, 16, 5, dir / "tiling.exr", nullptr);
  CHECK(CompressedBtf(dir / "tiling.exr").info().texel_size_mm == 0.125);
}

TEST_CASE("cli render: without --uv-scale the file's texel size sets the scale", "[render][cli][gpu]") {
  test::ScratchDir dir("physical_scale_cli");
  const auto generated = test::make_compressed_material(dir / "gen.exr", "leather", 16, test13(), 3, Storage::Half);
  // The same kind of material, said to have 0.25 mm texels.
  GeneratedBtf btf(MaterialParams{"leather", 3, 16}, test13(), test13(), gpu::ComputeBackend::Cpu);
  SizedSource sized(btf, 0.25);
  CompressOptions o;
  o.components = 3;
  o.backend = gpu::ComputeBackend::Cpu;
  (void)compress_btf_to_file(sized, o, dir / "with.exr");
  REQUIRE(CompressedBtf(dir / "with.exr").info().texel_size_mm == 0.25);

  // A material of known texel size: the scale printed is physical_uv_scale on the mesh.
  const auto r = test::run_cli({"render", "--material", (dir / "with.exr").string(), "--mesh", "builtin:plane",
                                "--size", "16x16", "--out", (dir / "with.exr").string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  char expected[64];
  std::snprintf(expected, sizeof expected, "uv scale %.6g from the texel size 0.25 mm",
                double(static_cast<float>(render::physical_uv_scale(load_mesh("builtin:plane"), 0.25, 16))));
  CHECK(r.out.find(expected) != std::string::npos);

  // Unknown texel size: the scale is 1, the same image as --uv-scale 1.
  const auto a = test::run_cli({"render", "--material", generated.string(), "--mesh", "builtin:plane", "--size",
                                "16x16", "--out", (dir / "a.exr").string()});
  const auto b = test::run_cli({"render", "--material", generated.string(), "--mesh", "builtin:plane", "--size",
                                "16x16", "--uv-scale", "1", "--out", (dir / "b.exr").string()});
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(a.out.find("uv scale") == std::string::npos);
  CHECK(read_image_file(dir / "a.exr").rgb == read_image_file(dir / "b.exr").rgb);
  // The same texels at the physical scale give another picture.
  CHECK(read_image_file(dir / "with.exr").rgb != read_image_file(dir / "a.exr").rgb);
}
