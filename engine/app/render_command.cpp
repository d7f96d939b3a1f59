// The render command's work: the camera and lights from the options, then one headless render.
#include "app/render_command.hpp"

#include <cstdio>

#include "app/arguments.hpp"
#include "core/error.hpp"
#include "render/environment.hpp"
#include "render/environment_render.hpp"
#include "render/physical_scale.hpp"

namespace vkbtf::app {

namespace {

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

}  // namespace

void check_render_lights(const RenderOptions& o) {
  if (o.texture_space)
    VKBTF_CHECK(
        (o.lights.size() == 1 || (o.lights.empty() && !o.env.empty())) &&
            (o.lights.empty() || o.lights[0].find(':') == std::string::npos),
        "render --texture-space: give exactly one --light THETA,PHI (local directions), or --env with at most one");
  else
    for (const std::string& l : o.lights)
      VKBTF_CHECK(l.find(':') != std::string::npos, "render: light '" << l << "' must be dir:AZ,EL or point:X,Y,Z");
}

std::vector<render::EnvironmentLight> environment_lights_of(const RenderOptions& o) {
  if (o.env.empty()) return {};
  const render::EnvironmentMap env = render::load_environment(o.env);
  render::EnvironmentLightOptions lo;
  lo.count = o.env_lights;
  lo.intensity = o.env_intensity;
  lo.rotate_deg = o.env_rotate;
  lo.upper_only = o.texture_space;
  return render::environment_lights(env.image, lo);
}

RenderResult render_material(const gpu::Context& ctx, const MaterialFile& file, const render::MaterialGpu& material,
                             const RenderOptions& o, const std::vector<render::EnvironmentLight>& env_lights) {
  RenderResult r;
  if (o.texture_space) {
    const std::vector<double> view = numbers_of(o.view);
    const render::LightBlend blend = render::parse_light_blend(o.light_blend);
    if (o.env.empty()) {
      const std::vector<double> light = numbers_of(o.lights[0]);
      r.image = render::render_texture_space_image(ctx, material, Direction{view[0], view[1]},
                                                   Direction{light[0], light[1]}, 1.0f, blend);
      return r;
    }
    r.image = render::render_texture_space_lit(ctx, material, Direction{view[0], view[1]}, env_lights, blend);
    if (!o.lights.empty()) {
      const std::vector<double> light = numbers_of(o.lights[0]);
      const Image punctual = render::render_texture_space_image(ctx, material, Direction{view[0], view[1]},
                                                                Direction{light[0], light[1]}, 1.0f, blend);
      for (std::size_t i = 0; i < r.image.rgb.size(); ++i) r.image.rgb[i] += punctual.rgb[i];
    }
    return r;
  }
  r.mesh_rendered = true;
  r.mesh = load_mesh(o.mesh, {mesh_mapping_from_name(o.mapping), &r.mesh_notes});
  render::SceneParams& scene = r.scene;
  const std::size_t x = o.size.find('x');
  scene.width = static_cast<std::uint32_t>(std::stoul(o.size.substr(0, x)));
  scene.height = static_cast<std::uint32_t>(std::stoul(o.size.substr(x + 1)));
  r.bounds = render::mesh_bounds(r.mesh);
  frame_scene(o, r.bounds, scene);
  if (o.lights.empty() && o.env.empty()) scene.lights.push_back(render::default_light(scene.camera));
  for (const std::string& l : o.lights) scene.lights.push_back(light_from_spec(l));
  VKBTF_CHECK(scene.lights.size() + env_lights.size() <= render::kMaxDrawLights,
              "render: " << scene.lights.size() << " lights and " << env_lights.size()
                         << " of the environment; at most " << render::kMaxDrawLights << " in all (one pass)");
  scene.uv_scale = static_cast<float>(o.uv_scale);
  if (o.uv_scale == 0.0) {
    const double texel_mm = file.texel_size_mm();
    scene.uv_scale =
        texel_mm > 0 ? static_cast<float>(render::physical_uv_scale(r.mesh, texel_mm, material.size().width)) : 1.0f;
    if (texel_mm > 0) {
      char note[128];
      std::snprintf(note, sizeof note, "uv scale %.6g from the texel size %.6g mm", double(scene.uv_scale), texel_mm);
      r.uv_scale_note = note;
    }
  }
  scene.uv_rotate_deg = static_cast<float>(o.uv_rotate);
  scene.nearest_mip_level = o.nearest_mip_level;
  scene.light_blend = render::parse_light_blend(o.light_blend);
  scene.shading =
      o.shading == "forward" ? render::SceneParams::Shading::Forward : render::SceneParams::Shading::Deferred;
  scene.background = {0.0f, 0.0f, 0.0f, 0.0f};  // alpha 0: the coverage is the alpha channel
  r.image = o.env.empty() ? render::render_mesh_image(ctx, material, r.mesh, scene)
                          : render::render_mesh_image_lit(ctx, material, r.mesh, scene, env_lights);
  return r;
}

}  // namespace vkbtf::app
