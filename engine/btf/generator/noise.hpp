// Seeded, non-periodic noise on integer lattices for the procedural materials: an integer hash,
// smooth value noise, fractal sums and jittered-point (cellular) queries. Nothing here wraps.
#pragma once
#include <cstdint>

namespace vkbtf::generator {

// A well-mixed 32-bit hash of a lattice point, a seed and a salt (which pattern asks).
[[nodiscard]] std::uint32_t hash_point(std::int64_t x, std::int64_t y, std::uint32_t seed, std::uint32_t salt);
// The hash mapped to [0, 1).
[[nodiscard]] double hash01(std::int64_t x, std::int64_t y, std::uint32_t seed, std::uint32_t salt);

// Value noise in [0, 1]: lattice values interpolated with a C2 quintic fade; one lattice cell per unit.
[[nodiscard]] double value_noise(double x, double y, std::uint32_t seed, std::uint32_t salt);
// Sum of `octaves` value-noise layers (frequency ×2, amplitude ×0.5), normalised to [0, 1].
[[nodiscard]] double fractal_noise(double x, double y, int octaves, std::uint32_t seed, std::uint32_t salt);

// Nearest and second-nearest jittered feature points, one per unit lattice cell (cellular noise).
struct CellularResult {
  double f1 = 0, f2 = 0;                // distances to the nearest and second-nearest point
  std::int64_t cell_x = 0, cell_y = 0;  // lattice cell owning the nearest point
};
[[nodiscard]] CellularResult cellular(double x, double y, std::uint32_t seed, std::uint32_t salt);

}  // namespace vkbtf::generator
