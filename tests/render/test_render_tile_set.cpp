// Renderer tile-set path: a synthetic tile set whose atlas cells have distinct constant colours,
// drawn on a plane seen straight down, shows at every tile of the infinite tiling the atlas cell
// that engine/synth/tiling.cpp's edge hash gives (the shader's Wei-atlas lookup end to end).
#include <catch2/catch.hpp>

#include "gpu/gpu_test_context.hpp"
#include "support.hpp"
#include "synth/tileset_file.hpp"
#include "io/mesh_builtin.hpp"
#include "render/headless.hpp"
#include "synth/atlas.hpp"
#include "synth/tiling.hpp"

using namespace vkbtf;
using namespace vkbtf::render;

namespace {

glm::vec3 cell_colour(int column, int row) { return {0.1f + 0.2f * column, 0.1f + 0.2f * row, 0.5f}; }

constexpr int T = 8, A = 4 * T;
constexpr std::uint64_t kSeed = 0x1234567800000007ull;

// The atlas mean: each cell one colour; eigen-textures 0.
void fill_atlas(std::vector<float>& mean, std::vector<float>& eigen) {
  mean.assign(static_cast<std::size_t>(A) * A * 3, 0.0f);
  eigen.assign(mean.size(), 0.0f);
  for (int y = 0; y < A; ++y)
    for (int x = 0; x < A; ++x) {
      const glm::vec3 c = cell_colour(x / T, y / T);
      for (int ch = 0; ch < 3; ++ch) mean[(static_cast<std::size_t>(y) * A + x) * 3 + ch] = c[ch];
    }
}

// A plane seen straight down: every tile interior shows the colour of its hashed atlas cell.
void check_tiling(gpu::Context& ctx, const MaterialGpu& material, std::uint64_t seed) {
  SceneParams scene;
  scene.width = scene.height = 64;
  scene.camera.elevation_deg = 90.0;
  scene.camera.distance = 3.0;
  scene.camera.orthographic = true;
  scene.uv_scale = 2.0f;  // the plane shows 2 atlas widths = 8 x 8 tiles, one pixel per texel
  scene.lights = {Light{LightType::Directional, direction_from_azimuth_elevation(0, 90), glm::vec3(1.0f)}};
  const Image img = render_mesh_image(ctx, material, make_builtin_mesh("plane"), scene);
  int checked = 0;
  std::vector<int> cells_seen(16, 0);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x % T == 0 || x % T == T - 1 || y % T == 0 || y % T == T - 1) continue;  // tile borders filter across
      const synth::Texel cell = synth::atlas_cell(synth::hashed_tile(x / T, y / T, seed));
      const glm::vec3 want = cell_colour(cell.x, cell.y);
      INFO("pixel " << x << ", " << y << " tile " << x / T << ", " << y / T << " cell " << cell.x << ", " << cell.y);
      for (int ch = 0; ch < 3; ++ch) REQUIRE(std::abs(img.at(x, y)[ch] - want[ch]) < 1e-3f);
      ++checked;
      ++cells_seen[cell.y * 4 + cell.x];
    }
  CHECK(checked == 64 * 36);
  int distinct = 0;
  for (int n : cells_seen) distinct += n > 0 ? 1 : 0;
  CHECK(distinct >= 8);  // the 64 tiles use many different atlas cells
}

}  // namespace

TEST_CASE("render tile set: each tile shows the atlas cell of its hashed edge colours", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  const std::uint64_t seed = kSeed;
  MaterialSource src;
  src.kind = MaterialKind::TileSet;
  src.name = "synthetic tile set";
  src.width = src.height = A;
  src.views = test13();
  src.lights = test13();
  src.components = 1;
  src.weights.assign(13 * 13, 0.0f);
  src.tile_size = T;
  src.seed32 = static_cast<std::uint32_t>(seed) ^ static_cast<std::uint32_t>(seed >> 32);
  src.read_view = [](std::size_t, std::vector<float>& mean, std::vector<float>& eigen) { fill_atlas(mean, eigen); };
  const MaterialGpu material(ctx, src);
  REQUIRE(material.kind() == MaterialKind::TileSet);
  check_tiling(ctx, material, seed);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}

TEST_CASE("render tile set: a tile-set file uploads and tiles with its own seed", "[render][gpu]") {
  gpu::Context& ctx = test::gpu_context();
  test::ScratchDir dir("render_tileset_file");
  synth::TileSetHeader h;
  h.tile_size = T;
  h.overlap = 0;
  h.epsilon = 0.25;
  h.seed = kSeed;
  h.diamonds.horizontal = {synth::Texel{4, 4}, synth::Texel{8, 8}};
  h.diamonds.vertical = {synth::Texel{8, 4}, synth::Texel{4, 8}};
  h.exemplar_width = 16;
  h.exemplar_height = 16;
  h.views = test13();
  h.lights = test13();
  h.components = 1;
  h.storage = Storage::Half;
  h.source = "synthetic";
  h.source_btf = "synthetic";
  h.settings = "{}";
  h.weights.assign(13 * 13, 0.0f);
  h.eigenvalues.assign(13 * 13, 0.0);
  h.dropped.assign(13, 0);
  const auto path = dir / "t.exr";
  {
    synth::TileSetWriter w(path, h);
    synth::AtlasLayers layers;
    fill_atlas(layers.mean, layers.eigen);
    for (std::size_t v = 0; v < 13; ++v) w.write_view(v, layers);
    (void)w.commit();
  }
  const synth::TileSet file(path);
  const MaterialGpu material = MaterialGpu::from_tile_set(ctx, file);
  REQUIRE(material.kind() == MaterialKind::TileSet);
  REQUIRE(material.tile_size() == T);
  check_tiling(ctx, material, kSeed);
  REQUIRE_NO_VALIDATION_MESSAGES(ctx);
}
