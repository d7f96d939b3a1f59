// Directions in the sample's local frame (docs/design.md §2) and the direction sets a dataset carries:
// the Bonn 81 sampling, the UBO2014 151 dome, test13, and arbitrary lists.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vkbtf {

// θ polar from +z (the normal), φ azimuth from +x (texture u) towards +y (up in the image), degrees.
struct Direction {
  double theta_deg = 0;
  double phi_deg = 0;

  [[nodiscard]] glm::dvec3 vec() const;                   // x = sinθ cosφ, y = sinθ sinφ, z = cosθ
  [[nodiscard]] static Direction from_vec(glm::dvec3 v);  // v need not be normalised; φ in [0, 360)
  // Normalises φ into [0, 360) (negative azimuths as stored by some files), and φ = 0 at the pole.
  [[nodiscard]] static Direction normalised(double theta_deg, double phi_deg);
};

// Angle between two directions, degrees.
[[nodiscard]] double angle_between_deg(const Direction& a, const Direction& b);

class DirectionSet {
 public:
  DirectionSet() = default;
  DirectionSet(std::string name, std::vector<Direction> dirs);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t size() const { return dirs_.size(); }
  [[nodiscard]] const Direction& operator[](std::size_t i) const { return dirs_[i]; }
  [[nodiscard]] const std::vector<Direction>& all() const { return dirs_; }
  [[nodiscard]] auto begin() const { return dirs_.begin(); }
  [[nodiscard]] auto end() const { return dirs_.end(); }

  // Index of the direction whose θ and φ match within `tol_deg` (φ ignored at the pole).
  [[nodiscard]] std::optional<std::size_t> find(double theta_deg, double phi_deg, double tol_deg = 0.05) const;
  // Index of the direction at the smallest angle from d.
  [[nodiscard]] std::size_t nearest(const Direction& d) const;
  // True when every angle is an integer number of degrees (image-folder names can carry it).
  [[nodiscard]] bool integer_angles() const;
  [[nodiscard]] bool operator==(const DirectionSet& o) const;

 private:
  std::string name_;
  std::vector<Direction> dirs_;
};

// Rings of directions: θ, count, φ offset; φ evenly spaced from the offset.
struct Ring {
  double theta_deg;
  int count;
  double phi_offset_deg = 0;
};
[[nodiscard]] DirectionSet make_ring_set(std::string name, const std::vector<Ring>& rings);

[[nodiscard]] DirectionSet bonn81();  // θ = 0,15,…,75 with 1,6,12,18,20,24
[[nodiscard]] DirectionSet ubo151();  // UBO2014 dome 1
[[nodiscard]] DirectionSet test13();  // θ = 0, 30 ×6, 60 ×6
// "bonn81" | "ubo151" | "test13"; vkbtf::Error for anything else.
[[nodiscard]] DirectionSet sampling_by_name(const std::string& name);

}  // namespace vkbtf
