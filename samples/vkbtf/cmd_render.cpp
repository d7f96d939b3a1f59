// `vkbtf render`: a compressed BTF or a tile set on a mesh (built-in or glTF) under directional and point lights,
// or in texture space at forced local directions; headless, written as linear EXR or as a PNG
// after exposure and tone mapping.
#include <cmath>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "compress/compressed_file.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "io/mesh.hpp"
#include "render/headless.hpp"
#include "render/physical_scale.hpp"
#include "synth/tileset_file.hpp"

namespace vkbtf::cli {

namespace {

std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> v;
  (void)parse_number_list(text, v);
  return v;
}

render::Light light_of(const std::string& spec) {
  render::Light light;
  const bool point = spec.rfind("point:", 0) == 0;
  const std::vector<double> v = numbers_of(spec.substr(spec.find(':') + 1));
  light.type = point ? render::LightType::Point : render::LightType::Directional;
  light.vector = point ? glm::vec3(float(v[0]), float(v[1]), float(v[2]))
                       : render::direction_from_azimuth_elevation(v[0], v[1]);
  const std::size_t n = point ? 3 : 2;
  light.radiance = glm::vec3(v.size() > n ? static_cast<float>(v[n]) : 1.0f);
  return light;
}

// Exposure (stops) and tone mapping for display.
Image display_image(const Image& linear, double exposure, const std::string& tone_map) {
  Image out = linear;
  const float scale = static_cast<float>(std::exp2(exposure));
  for (float& v : out.rgb) {
    v *= scale;
    if (tone_map == "reinhard") v = v / (1.0f + v);
  }
  return out;
}

}  // namespace


int run_render(const RenderOptions& o) {
  const std::filesystem::path out(o.out);
  const std::string ext = out.extension().string();
  VKBTF_CHECK(ext == ".png" || ext == ".exr", o.out << ": output must end in .png or .exr");
  if (o.texture_space)
    VKBTF_CHECK(o.lights.size() == 1 && o.lights[0].find(':') == std::string::npos,
                "render --texture-space: give exactly one --light THETA,PHI (local directions)");
  else
    for (const std::string& l : o.lights)
      VKBTF_CHECK(l.find(':') != std::string::npos, "render: light '" << l << "' must be dir:AZ,EL or point:X,Y,Z");
  VKBTF_CHECK(std::filesystem::exists(o.material), o.material << ": file not found");
  const bool tile_set = synth::is_tile_set_file(o.material);
  if (!tile_set && !is_compressed_file(o.material)) {
    const std::string damage = openexr_damage(o.material);  // a truncated or corrupt OpenEXR file says so
    if (!damage.empty()) throw Error(damage);
    throw file_error(o.material, "not a vkbtf compressed BTF or tile set (vkbtf.kind = compressed | tileset)");
  }
  auto ctx = gpu::Context::create();
  std::unique_ptr<CompressedBtf> compressed;
  std::unique_ptr<synth::TileSet> tiles;
  std::unique_ptr<render::MaterialGpu> material_ptr;
  if (tile_set) {
    tiles = std::make_unique<synth::TileSet>(o.material);
    material_ptr = std::make_unique<render::MaterialGpu>(render::MaterialGpu::from_tile_set(*ctx, *tiles));
  } else {
    compressed = std::make_unique<CompressedBtf>(o.material);
    material_ptr = std::make_unique<render::MaterialGpu>(render::MaterialGpu::from_compressed(*ctx, *compressed));
  }
  const render::MaterialGpu& material = *material_ptr;

  Image image;
  if (o.texture_space) {
    const std::vector<double> view = numbers_of(o.view), light = numbers_of(o.lights[0]);
    image = render::render_texture_space_image(*ctx, material, Direction{view[0], view[1]},
                                               Direction{light[0], light[1]});
  } else {
    const Mesh mesh = load_mesh(o.mesh, {mesh_mapping_from_name(o.mapping)});
    render::SceneParams scene;
    const std::size_t x = o.size.find('x');
    scene.width = static_cast<std::uint32_t>(std::stoul(o.size.substr(0, x)));
    scene.height = static_cast<std::uint32_t>(std::stoul(o.size.substr(x + 1)));
    const std::vector<double> cam = numbers_of(o.camera);
    scene.camera.azimuth_deg = cam[0];
    scene.camera.elevation_deg = cam[1];
    scene.camera.distance = cam[2];
    VKBTF_CHECK(cam[2] > 0, "render: camera distance must be positive, got " << cam[2]);
    if (o.lights.empty()) scene.lights.push_back(light_of("dir:30,60"));
    for (const std::string& l : o.lights) scene.lights.push_back(light_of(l));
    VKBTF_CHECK(scene.lights.size() <= 4, "render: at most 4 lights, got " << scene.lights.size());
    scene.uv_scale = static_cast<float>(o.uv_scale);
    if (o.uv_scale == 0.0) {
      const double texel_mm = compressed ? compressed->info().texel_size_mm : tiles->header().texel_size_mm;
      scene.uv_scale = texel_mm > 0 ? static_cast<float>(render::physical_uv_scale(mesh, texel_mm, material.size().width))
                                    : 1.0f;
      if (texel_mm > 0) std::printf("uv scale %.6g from the texel size %.6g mm\n", double(scene.uv_scale), texel_mm);
    }
    scene.uv_rotate_deg = static_cast<float>(o.uv_rotate);
    scene.nearest_mip_level = o.nearest_mip_level;
    scene.shading = o.shading == "forward" ? render::SceneParams::Shading::Forward : render::SceneParams::Shading::Deferred;
    image = render::render_mesh_image(*ctx, material, mesh, scene);
  }
  AtomicOutput output(out);
  if (ext == ".exr")
    write_exr(output.temp_path(), image);
  else
    write_png(output.temp_path(), display_image(image, o.exposure, o.tone_map), 8, 6);
  output.commit();
  std::printf("%s: %d x %d\n", o.out.c_str(), image.width, image.height);
  return 0;
}

}  // namespace vkbtf::cli
