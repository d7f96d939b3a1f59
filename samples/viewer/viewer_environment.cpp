// Loading the viewer's environment (viewer_environment.hpp).
#include "viewer_environment.hpp"

#include "render/environment.hpp"

namespace vkbtf::viewer {

render::DrawEnvironment load_viewer_environment(const std::string& spec) {
  render::DrawEnvironment environment;
  if (spec.empty()) return environment;
  const Image map = spec == "sky" || spec == "studio" ? render::generate_environment(spec, 512)
                                                      : render::load_environment(spec).image;
  environment.lights = render::environment_lights(map, {});
  return environment;
}

}  // namespace vkbtf::viewer
