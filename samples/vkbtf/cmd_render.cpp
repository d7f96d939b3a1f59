// `vkbtf render`: the application layer's render (app/render_command.hpp) written as linear EXR or
// as a PNG after exposure and tone mapping, with its description on stderr and --report.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/display.hpp"
#include "app/material_file.hpp"
#include "app/render_command.hpp"
#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"

namespace vkbtf::cli {

namespace {

// What render used, on stderr (unless -q) and in --report: the mesh, its bounds, the camera, the
// lights and the coverage, with a warning when the mesh covers no pixel, under 1 % or all of them.
void describe_render(const RenderOptions& o, const Mesh& mesh, const std::vector<std::string>& notes,
                     const render::SceneBounds& b, const render::SceneParams& scene, const Image& image) {
  const render::CameraParams& c = scene.camera;
  const double covered = render::coverage(image);
  const std::string warning = render::coverage_warning(covered);
  if (!o.quiet) {
    for (const std::string& note : notes) std::fprintf(stderr, "%s: note: %s\n", o.mesh.c_str(), note.c_str());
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
  j["bounds"] = {{"min", {b.min.x, b.min.y, b.min.z}},
                 {"max", {b.max.x, b.max.y, b.max.z}},
                 {"center", {b.center().x, b.center().y, b.center().z}},
                 {"radius", b.radius()}};
  j["camera"] = {{"azimuth_deg", c.azimuth_deg},
                 {"elevation_deg", c.elevation_deg},
                 {"distance", c.distance},
                 {"target", {c.target.x, c.target.y, c.target.z}},
                 {"fov_y_deg", c.fov_y_deg},
                 {"near", c.near_plane},
                 {"far", c.far_plane}};
  nlohmann::json lights = nlohmann::json::array();
  for (const render::Light& l : scene.lights)
    lights.push_back({{"type", l.type == render::LightType::Point ? "point" : "directional"},
                      {"vector", {l.vector.x, l.vector.y, l.vector.z}},
                      {"intensity", {l.radiance.r, l.radiance.g, l.radiance.b}}});
  j["lights"] = lights;
  j["notes"] = notes;
  if (!o.env.empty())
    j["environment"] = {
        {"file", o.env}, {"intensity", o.env_intensity}, {"rotate_deg", o.env_rotate}, {"lights", o.env_lights}};
  j["light_blend"] = render::light_blend_name(scene.light_blend);
  j["size"] = {scene.width, scene.height};
  j["coverage"] = covered;
  j["warning"] = warning;
  const std::string text = j.dump(2) + "\n";
  write_file_atomically(o.report, text.data(), text.size());
}

}  // namespace

int run_render(const RenderOptions& o) {
  const std::filesystem::path out(o.out);
  const std::string ext = out.extension().string();
  VKBTF_CHECK(ext == ".png" || ext == ".exr", o.out << ": output must end in .png or .exr");
  app::check_render_lights(o);
  if (!o.report.empty() && std::filesystem::path(o.report).extension() != ".json")
    throw file_error(o.report, "the report is JSON: give a .json path");
  const app::MaterialFile file = app::open_material_file(o.material);
  // The environment is read and checked before anything is rendered (a bad map writes nothing).
  const std::vector<render::EnvironmentLight> env_lights = app::environment_lights_of(o);
  auto ctx = gpu::Context::create();
  const render::MaterialGpu material = app::upload_material(*ctx, file);
  const app::RenderResult result = app::render_material(*ctx, file, material, o, env_lights);
  if (!result.uv_scale_note.empty()) std::printf("%s\n", result.uv_scale_note.c_str());
  const Image& image = result.image;
  if (result.mesh_rendered) describe_render(o, result.mesh, result.mesh_notes, result.bounds, result.scene, image);
  AtomicOutput output(out);
  if (ext == ".exr") {
    write_exr(output.temp_path(), image);  // linear radiance, background 0, alpha = coverage
  } else {
    Image shown = app::display_image(image, o.exposure, o.tone_map);
    if (!o.texture_space) app::composite_background(shown, o.background);
    write_png(output.temp_path(), shown, 8, 6);
  }
  output.commit();
  std::printf("%s: %d x %d\n", o.out.c_str(), image.width, image.height);
  return 0;
}

}  // namespace vkbtf::cli
