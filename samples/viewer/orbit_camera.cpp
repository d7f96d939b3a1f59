// Orbit camera and light updates with their limits.
#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace vkbtf::viewer {

namespace {
constexpr double kDegreesPerPixel = 0.3;
double wrap_degrees(double a) { return a - 360.0 * std::floor(a / 360.0); }
}  // namespace

void OrbitState::orbit_camera(double dx, double dy) {
  camera_azimuth = wrap_degrees(camera_azimuth - dx * kDegreesPerPixel);
  camera_elevation = std::clamp(camera_elevation + dy * kDegreesPerPixel, -89.0, 89.0);
}

void OrbitState::move_light(double dx, double dy) {
  light_azimuth = wrap_degrees(light_azimuth - dx * kDegreesPerPixel);
  light_elevation = std::clamp(light_elevation + dy * kDegreesPerPixel, 0.0, 90.0);
}

void OrbitState::zoom(double steps) { camera_distance = std::clamp(camera_distance * std::pow(0.9, steps), 0.5, 50.0); }

}  // namespace vkbtf::viewer
