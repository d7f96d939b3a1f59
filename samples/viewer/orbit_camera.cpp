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

void OrbitState::zoom(double steps) {
  camera_distance = std::clamp(camera_distance * std::pow(0.9, steps), 0.02 * scene_radius, 200.0 * scene_radius);
}

void OrbitState::pan(double dx, double dy, double height) {
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  const double per_pixel = 2.0 * camera_distance * std::tan(20.0 * kDegToRad) / std::max(height, 1.0);
  const double az = camera_azimuth * kDegToRad, el = camera_elevation * kDegToRad;
  // The camera's right and up vectors (azimuth 0 looks from +X, 90 from −Z; +Y up).
  const double right[3] = {std::sin(az), 0.0, std::cos(az)};
  const double up[3] = {-std::sin(el) * std::cos(az), std::cos(el), std::sin(el) * std::sin(az)};
  for (int i = 0; i < 3; ++i) target[i] += per_pixel * (-dx * right[i] + dy * up[i]);
}

void OrbitState::frame(const double center[3], double radius, double distance) {
  for (int i = 0; i < 3; ++i) target[i] = center[i];
  scene_radius = std::max(radius, 1e-9);
  camera_distance = distance;
}

}  // namespace vkbtf::viewer
