// The viewer's interactive state: an orbit camera (azimuth, elevation, distance around a target)
// and a directional light (azimuth, elevation), changed by mouse drags, scrolling and keys, with
// the limits that keep them valid; zoom and pan scale with the scene's size.
#pragma once

namespace vkbtf::viewer {

struct OrbitState {
  double camera_azimuth = 30.0, camera_elevation = 30.0, camera_distance = 3.5;
  double target[3] = {0.0, 0.0, 0.0};
  double scene_radius = 1.0;  // the bounding sphere of the shown mesh: zoom limits and pan speed
  double light_azimuth = 40.0, light_elevation = 50.0;
  double exposure = 0.0;           // stops
  bool paper_light_blend = false;  // B toggles render::LightBlend::Paper / Cosine

  // Mouse drag by (dx, dy) pixels: 0.3 degrees a pixel; elevation kept within ±89 degrees
  // (the light: 0 .. 90, above the ground plane).
  void orbit_camera(double dx, double dy);
  void move_light(double dx, double dy);
  // Scroll: each step scales the distance by 0.9 (towards) or 1/0.9, within 0.02 .. 200 scene radii.
  void zoom(double steps);
  // Drag by (dx, dy) pixels of a window `height` pixels high with a 40° vertical field of view:
  // the target moves in the view plane so the scene follows the cursor.
  void pan(double dx, double dy, double height);
  // Frames a scene: the target at `center`, the distance that fits the radius (render/framing.hpp).
  void frame(const double center[3], double radius, double distance);
};

}  // namespace vkbtf::viewer
