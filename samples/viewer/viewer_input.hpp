// The viewer's input: what the GLFW callbacks (mouse, scroll, keys, resizes, dropped files) change
// and the frame loop reads, its start from the options, and the callbacks themselves.
#pragma once
#include <string>

#include "orbit_camera.hpp"
#include "viewer_app.hpp"

struct GLFWwindow;

namespace vkbtf::viewer {

struct Input {
  OrbitState state;
  bool left = false, right = false, middle = false, shift = false;
  bool frame_requested = true;  // F, and on load: frame the shown mesh
  int height = 1;
  double x = 0, y = 0;
  bool resized = false;
  int material_step = 0, mesh_step = 0;
  double env_rotate = 0;    // [ and ]
  bool light_on = true;     // L
  std::string dropped_env;  // a file dropped on the window, loaded by the loop
};

// The camera, light, exposure and environment the options start with; the directional light is
// on only without an environment.
[[nodiscard]] Input initial_input(const ViewerOptions& options);

// Points the window's user pointer at `input` and installs the callbacks that change it.
void install_callbacks(GLFWwindow* window, Input& input);

}  // namespace vkbtf::viewer
