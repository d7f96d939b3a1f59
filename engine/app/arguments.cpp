// The shared argument syntax: number lists, sizes, directions and light specs, and the checks of
// `vkbtf render`'s arguments (the CLI's validators; the Python module's keyword checks).
#include "app/arguments.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"

namespace vkbtf::app {

bool parse_number_list(const std::string& text, std::vector<double>& out) {
  out.clear();
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    std::size_t used = 0;
    try {
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) return false;
      out.push_back(v);
    } catch (const std::exception&) {
      return false;
    }
  }
  return !text.empty() && text.back() != ',';
}

std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> v;
  (void)parse_number_list(text, v);
  return v;
}

bool parse_size(const std::string& text, int& width, int& height) {
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%dx%d%n", &width, &height, &consumed) != 2) return false;
  return consumed == static_cast<int>(text.size());
}

Direction parse_direction(const std::string& text, const char* what) {
  double theta = 0, phi = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf%c", &theta, &phi, &tail) != 2 || !std::isfinite(theta) || !std::isfinite(phi))
    throw Error(std::string("--") + what + " '" + text + "': expected THETA,PHI in degrees");
  return {theta, phi};
}

render::Light light_from_spec(const std::string& spec) {
  render::Light light;
  const bool point = spec.rfind("point:", 0) == 0;
  const std::vector<double> v = numbers_of(spec.substr(spec.find(':') + 1));
  light.type = point ? render::LightType::Point : render::LightType::Directional;
  light.vector =
      point ? glm::vec3(float(v[0]), float(v[1]), float(v[2])) : render::direction_from_azimuth_elevation(v[0], v[1]);
  const std::size_t n = point ? 3 : 2;
  light.radiance = glm::vec3(v.size() > n ? static_cast<float>(v[n]) : 1.0f);
  return light;
}

std::string check_render_size(const std::string& value) {
  const std::size_t x = value.find('x');
  std::vector<double> w, h;
  if (x == std::string::npos || !parse_number_list(value.substr(0, x), w) ||
      !parse_number_list(value.substr(x + 1), h) || w.size() != 1 || h.size() != 1 || w[0] != std::floor(w[0]) ||
      h[0] != std::floor(h[0]) || w[0] < 1 || h[0] < 1 || w[0] > 16384 || h[0] > 16384)
    return "size must be WxH with whole numbers 1 .. 16384, got '" + value + "'";
  return {};
}

std::string check_render_numbers(const std::string& value, int min_count, int max_count) {
  std::vector<double> v;
  if (!parse_number_list(value, v) || static_cast<int>(v.size()) < min_count || static_cast<int>(v.size()) > max_count)
    return "expected " + std::to_string(min_count) +
           (min_count == max_count ? "" : " to " + std::to_string(max_count)) + " comma-separated numbers, got '" +
           value + "'";
  return {};
}

std::string check_render_light(const std::string& value) {
  if (value.rfind("dir:", 0) == 0) return check_render_numbers(value.substr(4), 2, 3);
  if (value.rfind("point:", 0) == 0) return check_render_numbers(value.substr(6), 3, 4);
  if (check_render_numbers(value, 2, 2).empty()) return {};  // THETA,PHI with --texture-space
  return "a light is dir:AZ,EL[,INTENSITY], point:X,Y,Z[,INTENSITY] or (texture space) THETA,PHI, got '" + value + "'";
}

std::string check_render_camera(const std::string& value) {
  const std::size_t first = value.find(','), second = first == std::string::npos ? first : value.find(',', first + 1);
  if (second != std::string::npos && value.substr(second + 1) == "auto")
    return check_render_numbers(value.substr(0, second), 2, 2);
  if (check_render_numbers(value, 2, 3).empty()) return {};
  return "the camera is AZ,EL[,DIST|auto] (degrees, scene units), got '" + value + "'";
}

std::string check_render_background(const std::string& value) {
  if (value == "grey" || value == "black" || value == "white" || value == "transparent") return {};
  std::vector<double> v;
  if (parse_number_list(value, v) && v.size() == 3 && v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] <= 1 && v[1] <= 1 &&
      v[2] <= 1)
    return {};
  return "the background is grey, black, white, transparent or R,G,B (linear, 0 to 1), got '" + value + "'";
}

}  // namespace vkbtf::app
