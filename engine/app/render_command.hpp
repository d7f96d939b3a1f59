// `vkbtf render` as a function of its options: a compressed BTF or a tile set on a mesh (built-in
// or glTF) under directional and point lights, framed as render/framing.hpp says, or in texture
// space at forced local directions. The CLI binds its options to RenderOptions; the Python module
// fills the same struct, so every default is written here once.
#pragma once
#include <string>
#include <vector>

#include "app/material_file.hpp"
#include "core/image.hpp"
#include "io/mesh.hpp"
#include "render/framing.hpp"
#include "render/environment_lights.hpp"
#include "render/headless.hpp"

namespace vkbtf::app {

struct RenderOptions {
  std::string material;
  std::string mesh = "builtin:sphere";
  std::string mapping = "auto";     // auto | uv | triplanar (io/mesh.hpp MeshMapping)
  std::string size = "128x128";     // WxH
  std::string camera;               // AZ,EL[,DIST|auto]; empty: framed (render/framing.hpp)
  std::string target;               // X,Y,Z; empty: the centre of the mesh's bounds
  std::string background = "grey";  // PNG: grey | black | white | transparent | R,G,B
  std::string report;               // a .json file: bounds, camera, lights, coverage
  bool quiet = false;               // -q: no description line on stderr
  std::vector<std::string> lights;  // dir:AZ,EL[,I] | point:X,Y,Z[,I]
  double uv_scale = 0.0;            // 0: not given (physical size from the file, else 1)
  double uv_rotate = 0.0;
  double exposure = 0.0;               // stops, PNG only
  std::string tone_map = "clamp";      // clamp | reinhard, PNG only
  bool nearest_mip_level = false;      // RendererOptions::nearest_mip_level
  std::string shading = "deferred";    // deferred | forward (SceneParams::Shading)
  std::string light_blend = "cosine";  // cosine | paper (render::LightBlend)
  bool texture_space = false;
  std::string view = "0,0";  // THETA,PHI (texture space)
  std::string env;           // an environment map (.exr, .hdr); empty: none
  double env_intensity = 1.0;
  double env_rotate = 0.0;  // degrees added to every column's azimuth
  int env_lights = 32;      // lights of the environment's light set
  std::string out;
};

// The lights' syntax for the mode: with texture_space exactly one THETA,PHI (or none with an
// environment), else every light dir:... or point:...; vkbtf::Error with the CLI's message otherwise.
void check_render_lights(const RenderOptions& o);

// What a render made: the linear image (alpha = coverage for a mesh, background 0) and, for a
// mesh, what it used (for the description and the report).
struct RenderResult {
  Image image;
  bool mesh_rendered = false;
  Mesh mesh;
  render::SceneBounds bounds;
  render::SceneParams scene;
  std::string uv_scale_note;  // "uv scale S from the texel size T mm" when the file's size set it
  // The mesh loader's notes on accepted-but-ignored parts of the file (io/mesh.hpp), e.g. a
  // required extension that concerns only textures; the CLI prints them unless -q.
  std::vector<std::string> mesh_notes;
};

// The light set of o.env (docs/environment.md), read and checked (a bad map is refused before
// anything is rendered or written); empty without an environment.
[[nodiscard]] std::vector<render::EnvironmentLight> environment_lights_of(const RenderOptions& o);

// Renders `material` (opened and uploaded) as `o` says, adding `env_lights` (environment_lights_of)
// to the punctual lights; the argument syntax is checked before (check_render_lights, the CLI's
// validators). With an environment and no light, no default light is added.
[[nodiscard]] RenderResult render_material(const gpu::Context& ctx, const MaterialFile& file,
                                           const render::MaterialGpu& material, const RenderOptions& o,
                                           const std::vector<render::EnvironmentLight>& env_lights = {});

}  // namespace vkbtf::app
