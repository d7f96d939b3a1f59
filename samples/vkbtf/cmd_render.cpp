// `vkbtf render`: a compressed BTF or a tile set on a mesh (built-in or glTF) under directional and point lights,
// or in texture space at forced local directions; headless, written as linear EXR or as a PNG
// after exposure and tone mapping.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "compress/compressed_file.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "io/mesh.hpp"
#include "render/environment.hpp"
#include "render/environment_render.hpp"
#include "render/framing.hpp"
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

// The camera of --camera AZ,EL[,DIST|auto] and --target X,Y,Z: what is not given frames the
// mesh's bounds (render/framing.hpp); the clip planes always follow the bounds.
void frame_scene(const RenderOptions& o, const render::SceneBounds& bounds, render::SceneParams& scene) {
  render::CameraParams& camera = scene.camera;
  camera.azimuth_deg = render::kFramingAzimuthDeg;
  camera.elevation_deg = render::kFramingElevationDeg;
  camera.target = bounds.center();
  camera.distance = render::framing_distance(bounds, camera.fov_y_deg, double(scene.width) / double(scene.height));
  if (!o.camera.empty()) {
    const std::size_t comma = o.camera.find(',', o.camera.find(',') + 1);
    const std::vector<double> angles = numbers_of(o.camera.substr(0, comma));
    camera.azimuth_deg = angles[0];
    camera.elevation_deg = angles[1];
    if (comma != std::string::npos && o.camera.substr(comma + 1) != "auto") {
      camera.distance = numbers_of(o.camera.substr(comma + 1))[0];
      VKBTF_CHECK(camera.distance > 0, "render: camera distance must be positive, got " << camera.distance);
    }
  }
  if (!o.target.empty()) {
    const std::vector<double> t = numbers_of(o.target);
    camera.target = glm::dvec3(t[0], t[1], t[2]);
  }
  render::fit_clip_planes(camera, bounds);
}

// What render used, on stderr (unless -q) and in --report: the mesh, its bounds, the camera, the
// lights and the coverage, with a warning when the mesh covers no pixel, under 1 % or all of them.
void describe_render(const RenderOptions& o, const Mesh& mesh, const render::SceneBounds& b,
                     const render::SceneParams& scene, const Image& image) {
  const render::CameraParams& c = scene.camera;
  const double covered = render::coverage(image);
  const std::string warning = render::coverage_warning(covered);
  if (!o.quiet) {
    std::fprintf(stderr,
                 "render: %zu triangles, bounds (%.4g, %.4g, %.4g) .. (%.4g, %.4g, %.4g); camera %.4g,%.4g,%.4g "
                 "towards (%.4g, %.4g, %.4g); coverage %.2f %%\n",
                 mesh.triangle_count(), b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, c.azimuth_deg,
                 c.elevation_deg, c.distance, c.target.x, c.target.y, c.target.z, covered * 100.0);
  }
  if (!warning.empty()) std::fprintf(stderr, "vkbtf render: warning: %s\n", warning.c_str());
  if (o.report.empty()) return;
  nlohmann::json j;
  j["output"] = o.out;
  j["mesh"] = {{"source", o.mesh}, {"triangles", mesh.triangle_count()}, {"vertices", mesh.vertex_count()}};
  j["bounds"] = {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}},
                 {"center", {b.center().x, b.center().y, b.center().z}}, {"radius", b.radius()}};
  j["camera"] = {{"azimuth_deg", c.azimuth_deg}, {"elevation_deg", c.elevation_deg}, {"distance", c.distance},
                 {"target", {c.target.x, c.target.y, c.target.z}}, {"fov_y_deg", c.fov_y_deg},
                 {"near", c.near_plane}, {"far", c.far_plane}};
  nlohmann::json lights = nlohmann::json::array();
  for (const render::Light& l : scene.lights)
    lights.push_back({{"type", l.type == render::LightType::Point ? "point" : "directional"},
                      {"vector", {l.vector.x, l.vector.y, l.vector.z}},
                      {"intensity", {l.radiance.r, l.radiance.g, l.radiance.b}}});
  j["lights"] = lights;
  if (!o.env.empty())
    j["environment"] = {{"file", o.env}, {"intensity", o.env_intensity}, {"rotate_deg", o.env_rotate},
                        {"lights", o.env_lights}};
  j["light_blend"] = render::light_blend_name(scene.light_blend);
  j["size"] = {scene.width, scene.height};
  j["coverage"] = covered;
  j["warning"] = warning;
  const std::string text = j.dump(2) + "\n";
  write_file_atomically(o.report, text.data(), text.size());
}

// The PNG background behind uncovered pixels (a display colour, after exposure and tone mapping):
// grey (linear 0.18, sRGB 118), black, white, R,G,B (linear 0..1), or transparent (alpha kept).
void composite_background(Image& shown, const std::string& background) {
  if (shown.alpha.empty() || background == "transparent") return;
  glm::vec3 bg(0.18f);
  if (background == "black") bg = glm::vec3(0.0f);
  else if (background == "white") bg = glm::vec3(1.0f);
  else if (background != "grey") {
    const std::vector<double> v = numbers_of(background);
    bg = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
  }
  for (std::size_t t = 0; t < shown.texels(); ++t) {
    const float a = std::clamp(shown.alpha[t], 0.0f, 1.0f);
    for (int ch = 0; ch < 3; ++ch) shown.rgb[t * 3 + ch] = std::min(shown.rgb[t * 3 + ch], 1.0f) * a + bg[ch] * (1 - a);
  }
  shown.alpha.clear();
}

}  // namespace


int run_render(const RenderOptions& o) {
  const std::filesystem::path out(o.out);
  const std::string ext = out.extension().string();
  VKBTF_CHECK(ext == ".png" || ext == ".exr", o.out << ": output must end in .png or .exr");
  if (o.texture_space)
    VKBTF_CHECK((o.lights.size() == 1 || (o.lights.empty() && !o.env.empty())) &&
                    (o.lights.empty() || o.lights[0].find(':') == std::string::npos),
                "render --texture-space: give exactly one --light THETA,PHI (local directions), or --env with at most one");
  else
    for (const std::string& l : o.lights)
      VKBTF_CHECK(l.find(':') != std::string::npos, "render: light '" << l << "' must be dir:AZ,EL or point:X,Y,Z");
  if (!o.report.empty() && std::filesystem::path(o.report).extension() != ".json")
    throw file_error(o.report, "the report is JSON: give a .json path");
  VKBTF_CHECK(std::filesystem::exists(o.material), o.material << ": file not found");
  const bool tile_set = synth::is_tile_set_file(o.material);
  if (!tile_set && !is_compressed_file(o.material)) {
    const std::string damage = openexr_damage(o.material);  // a truncated or corrupt OpenEXR file says so
    if (!damage.empty()) throw Error(damage);
    throw file_error(o.material, "not a vkbtf compressed BTF or tile set (vkbtf.kind = compressed | tileset)");
  }
  // The environment is read and checked before anything is rendered (a bad map writes nothing).
  std::vector<render::EnvironmentLight> env_lights;
  if (!o.env.empty()) {
    const render::EnvironmentMap env = render::load_environment(o.env);
    render::EnvironmentLightOptions lo;
    lo.count = o.env_lights;
    lo.intensity = o.env_intensity;
    lo.rotate_deg = o.env_rotate;
    lo.upper_only = o.texture_space;
    env_lights = render::environment_lights(env.image, lo);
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
    const std::vector<double> view = numbers_of(o.view);
    const render::LightBlend blend = render::parse_light_blend(o.light_blend);
    image = render::render_texture_space_lit(*ctx, material, Direction{view[0], view[1]}, env_lights, blend);
    if (!o.lights.empty()) {
      const std::vector<double> light = numbers_of(o.lights[0]);
      const Image punctual = render::render_texture_space_image(*ctx, material, Direction{view[0], view[1]},
                                                                Direction{light[0], light[1]}, 1.0f, blend);
      for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] += punctual.rgb[i];
    }
  } else {
    const Mesh mesh = load_mesh(o.mesh, {mesh_mapping_from_name(o.mapping)});
    render::SceneParams scene;
    const std::size_t x = o.size.find('x');
    scene.width = static_cast<std::uint32_t>(std::stoul(o.size.substr(0, x)));
    scene.height = static_cast<std::uint32_t>(std::stoul(o.size.substr(x + 1)));
    const render::SceneBounds bounds = render::mesh_bounds(mesh);
    frame_scene(o, bounds, scene);
    if (o.lights.empty() && o.env.empty()) scene.lights.push_back(render::default_light(scene.camera));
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
    scene.light_blend = render::parse_light_blend(o.light_blend);
    scene.shading = o.shading == "forward" ? render::SceneParams::Shading::Forward : render::SceneParams::Shading::Deferred;
    scene.background = {0.0f, 0.0f, 0.0f, 0.0f};  // alpha 0: the coverage is the alpha channel
    image = render::render_mesh_image_lit(*ctx, material, mesh, scene, env_lights);
    describe_render(o, mesh, bounds, scene, image);
  }
  AtomicOutput output(out);
  if (ext == ".exr") {
    write_exr(output.temp_path(), image);  // linear radiance, background 0, alpha = coverage
  } else {
    Image shown = display_image(image, o.exposure, o.tone_map);
    if (!o.texture_space) composite_background(shown, o.background);
    write_png(output.temp_path(), shown, 8, 6);
  }
  output.commit();
  std::printf("%s: %d x %d\n", o.out.c_str(), image.width, image.height);
  return 0;
}

}  // namespace vkbtf::cli
