// The viewer's interactive state: an orbit camera (azimuth, elevation, distance around the
// origin) and a directional light (azimuth, elevation), changed by mouse drags, scrolling and keys,
// with the limits that keep them valid.
#pragma once

namespace vkbtf::viewer {

struct OrbitState {
  double camera_azimuth = 30.0, camera_elevation = 30.0, camera_distance = 3.5;
  double light_azimuth = 40.0, light_elevation = 50.0;
  double exposure = 0.0;  // stops

  // Mouse drag by (dx, dy) pixels: 0.3 degrees a pixel; elevation kept within ±89 degrees
  // (the light: 0 .. 90, above the ground plane).
  void orbit_camera(double dx, double dy);
  void move_light(double dx, double dy);
  // Scroll: each step scales the distance by 0.9 (towards) or 1/0.9, within 0.5 .. 50.
  void zoom(double steps);
};

}  // namespace vkbtf::viewer
