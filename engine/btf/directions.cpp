// Direction conversions and the built-in samplings.
#include "btf/directions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace vkbtf {

namespace {
constexpr double kPi = 3.14159265358979323846;
double rad(double d) { return d * kPi / 180.0; }
double deg(double r) { return r * 180.0 / kPi; }
double phi_distance(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}
}  // namespace

glm::dvec3 Direction::vec() const {
  const double t = rad(theta_deg), p = rad(phi_deg);
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

Direction Direction::normalised(double theta_deg, double phi_deg) {
  double p = std::fmod(phi_deg, 360.0);
  if (p < 0) p += 360.0;
  if (p >= 360.0 - 1e-9) p = 0.0;
  if (std::fabs(theta_deg) < 1e-9) p = 0.0;
  return {theta_deg, p};
}

Direction Direction::from_vec(glm::dvec3 v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  VKBTF_CHECK(len > 0 && std::isfinite(len), "direction vector is zero or not finite");
  v /= len;
  const double t = deg(std::acos(std::clamp(v.z, -1.0, 1.0)));
  const double p = (std::fabs(v.x) < 1e-15 && std::fabs(v.y) < 1e-15) ? 0.0 : deg(std::atan2(v.y, v.x));
  return normalised(t, p);
}

double angle_between_deg(const Direction& a, const Direction& b) {
  const glm::dvec3 u = a.vec(), w = b.vec();
  return deg(std::acos(std::clamp(u.x * w.x + u.y * w.y + u.z * w.z, -1.0, 1.0)));
}

DirectionSet::DirectionSet(std::string name, std::vector<Direction> dirs) : name_(std::move(name)) {
  dirs_.reserve(dirs.size());
  for (const auto& d : dirs) {
    VKBTF_CHECK(std::isfinite(d.theta_deg) && std::isfinite(d.phi_deg),
                "direction set " << name_ << ": angle is NaN or infinite");
    VKBTF_CHECK(d.theta_deg >= -1e-9 && d.theta_deg <= 90.0 + 1e-9,
                "direction set " << name_ << ": θ = " << d.theta_deg << "° is outside [0, 90]");
    dirs_.push_back(Direction::normalised(d.theta_deg, d.phi_deg));
  }
}

std::optional<std::size_t> DirectionSet::find(double theta_deg, double phi_deg, double tol_deg) const {
  const Direction q = Direction::normalised(theta_deg, phi_deg);
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    const auto& d = dirs_[i];
    if (std::fabs(d.theta_deg - q.theta_deg) > tol_deg) continue;
    if (d.theta_deg < tol_deg && q.theta_deg < tol_deg) return i;
    if (phi_distance(d.phi_deg, q.phi_deg) <= tol_deg) return i;
  }
  return std::nullopt;
}

std::size_t DirectionSet::nearest(const Direction& q) const {
  std::size_t best = 0;
  double best_angle = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < dirs_.size(); ++i) {
    const double a = angle_between_deg(dirs_[i], q);
    if (a < best_angle) best_angle = a, best = i;
  }
  return best;
}

bool DirectionSet::integer_angles() const {
  for (const auto& d : dirs_)
    if (std::fabs(d.theta_deg - std::round(d.theta_deg)) > 1e-6 || std::fabs(d.phi_deg - std::round(d.phi_deg)) > 1e-6)
      return false;
  return true;
}

bool DirectionSet::operator==(const DirectionSet& o) const {
  if (dirs_.size() != o.dirs_.size()) return false;
  for (std::size_t i = 0; i < dirs_.size(); ++i)
    if (std::fabs(dirs_[i].theta_deg - o.dirs_[i].theta_deg) > 1e-4 ||
        phi_distance(dirs_[i].phi_deg, o.dirs_[i].phi_deg) > 1e-4)
      return false;
  return true;
}

DirectionSet make_ring_set(std::string name, const std::vector<Ring>& rings) {
  std::vector<Direction> dirs;
  for (const auto& r : rings)
    for (int i = 0; i < r.count; ++i) dirs.push_back({r.theta_deg, r.phi_offset_deg + 360.0 * i / r.count});
  return DirectionSet(std::move(name), std::move(dirs));
}

DirectionSet bonn81() { return make_ring_set("bonn81", {{0, 1}, {15, 6}, {30, 12}, {45, 18}, {60, 20}, {75, 24}}); }

DirectionSet ubo151() {
  return make_ring_set("ubo151", {{0, 1},
                                  {11, 6, 15},
                                  {23.5, 12},
                                  {30, 12, 15},
                                  {37.5, 12},
                                  {45, 18},
                                  {52.5, 18, 7.5},
                                  {60, 24},
                                  {67.5, 24, 7.5},
                                  {75, 24}});
}

DirectionSet test13() { return make_ring_set("test13", {{0, 1}, {30, 6}, {60, 6}}); }

DirectionSet sampling_by_name(const std::string& name) {
  if (name == "bonn81") return bonn81();
  if (name == "ubo151") return ubo151();
  if (name == "test13") return test13();
  throw Error("unknown sampling '" + name + "' (expected bonn81, ubo151 or test13)");
}

}  // namespace vkbtf
