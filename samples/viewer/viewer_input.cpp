// The viewer's input callbacks (see viewer_input.hpp): drags orbit, pan and move the light, keys
// step through materials, meshes, the environment and the exposure.
#include "viewer_input.hpp"

#include <GLFW/glfw3.h>

namespace vkbtf::viewer {
namespace {

Input& input_of(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Input initial_input(const ViewerOptions& o) {
  Input input;
  input.state.camera_azimuth = o.camera_azimuth;
  input.state.camera_elevation = o.camera_elevation;
  input.state.camera_distance = o.camera_distance;
  input.state.light_azimuth = o.light_azimuth;
  input.state.light_elevation = o.light_elevation;
  input.state.exposure = o.exposure;
  input.state.paper_light_blend = o.paper_light_blend;
  input.env_rotate = o.env_rotate;
  input.light_on = o.env.empty();
  return input;
}

void install_callbacks(GLFWwindow* window, Input& input) {
  glfwSetWindowUserPointer(window, &input);
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { input_of(w).resized = true; });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    Input& in = input_of(w);
    if (button == GLFW_MOUSE_BUTTON_LEFT) in.left = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) in.right = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) in.middle = action == GLFW_PRESS;
    in.shift = (mods & GLFW_MOD_SHIFT) != 0;
    glfwGetCursorPos(w, &in.x, &in.y);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    Input& in = input_of(w);
    if (in.middle || (in.left && in.shift)) in.state.pan(x - in.x, y - in.y, in.height);
    else if (in.left) in.state.orbit_camera(x - in.x, y - in.y);
    if (in.right) in.state.move_light(x - in.x, in.y - y);
    in.x = x;
    in.y = y;
  });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0) input_of(w).dropped_env = paths[0];
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { input_of(w).state.zoom(dy); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    Input& in = input_of(w);
    switch (key) {
      case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
      case GLFW_KEY_LEFT: in.state.move_light(-15, 0); break;
      case GLFW_KEY_RIGHT: in.state.move_light(15, 0); break;
      case GLFW_KEY_UP: in.state.move_light(0, 15); break;
      case GLFW_KEY_DOWN: in.state.move_light(0, -15); break;
      case GLFW_KEY_M: ++in.material_step; break;
      case GLFW_KEY_N: ++in.mesh_step; break;
      case GLFW_KEY_B: in.state.paper_light_blend = !in.state.paper_light_blend; break;
      case GLFW_KEY_F: in.frame_requested = true; break;
      case GLFW_KEY_LEFT_BRACKET: in.env_rotate -= 15; break;
      case GLFW_KEY_RIGHT_BRACKET: in.env_rotate += 15; break;
      case GLFW_KEY_L: in.light_on = !in.light_on; break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD: in.state.exposure += 0.5; break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT: in.state.exposure -= 0.5; break;
      default: break;
    }
  });
}

}  // namespace vkbtf::viewer
