// A small in-memory BTF for the compression tests: per view, a few random positive textures mixed
// by smooth light-dependent weights, plus optional noise (full rank when noise > 0).
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "btf/dataset.hpp"
#include "btf/directions.hpp"
#include "core/error.hpp"

namespace vkbtf::test {

// Deterministic uniform numbers in [0, 1) from a 64-bit hash (same on every standard library).
inline double hash_uniform(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t x = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^
                    (c + 17) * 0x94D049BB133111EBull;
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0);
}

struct SyntheticOptions {
  int width = 16, height = 12;
  DirectionSet views = make_ring_set("test3", {{0, 1}, {45, 2}});
  DirectionSet lights = test13();
  int textures = 4;     // rank of the noise-free centred data is ≤ textures
  double noise = 0.01;  // amplitude of per-value noise (0: exactly low rank)
  std::uint64_t seed = 1;
};

class SyntheticBtf : public BtfSource {
 public:
  explicit SyntheticBtf(SyntheticOptions o = {}) : o_(std::move(o)) {
    info_.width = o_.width;
    info_.height = o_.height;
    info_.views = o_.views;
    info_.lights = o_.lights;
    info_.source = "synthetic:seed " + std::to_string(o_.seed);
  }
  const BtfInfo& info() const override { return info_; }
  std::vector<Image> read_view(std::size_t view) override {
    {
      const std::lock_guard<std::mutex> lock(threads_mutex_);
      reader_threads_.insert(std::this_thread::get_id());
    }
    ++reads_;
    if (fail_at_view_ >= 0 && view == static_cast<std::size_t>(fail_at_view_))
      throw Error(info_.source + ": simulated read failure at view " + std::to_string(view));
    std::vector<Image> out;
    for (std::size_t l = 0; l < info_.lights.size(); ++l) out.push_back(image(view, l));
    return out;
  }
  // Makes read_view(v) throw a vkbtf::Error (a source that fails part-way).
  void fail_at_view(int v) { fail_at_view_ = v; }
  int reads() const { return reads_; }
  // What concurrent_reads() says (false by default, as for BtfSource).
  void allow_concurrent_reads(bool allow) { concurrent_ = allow; }
  bool concurrent_reads() const override { return concurrent_; }
  // The threads read_view was called on since the last clear.
  std::set<std::thread::id> reader_threads() const {
    const std::lock_guard<std::mutex> lock(threads_mutex_);
    return reader_threads_;
  }
  void clear_reader_threads() {
    const std::lock_guard<std::mutex> lock(threads_mutex_);
    reader_threads_.clear();
  }

  Image image(std::size_t view, std::size_t light) const {
    const glm::dvec3 d = info_.lights[light].vec();
    Image im(o_.width, o_.height);
    for (int y = 0; y < o_.height; ++y)
      for (int x = 0; x < o_.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const std::uint64_t pix = (static_cast<std::uint64_t>(y) * o_.width + x) * 3 + c;
          double v = 0.2 * hash_uniform(o_.seed, view * 1000 + 999, pix);  // a base texture
          for (int t = 0; t < o_.textures; ++t) {
            const double tex = hash_uniform(o_.seed, view * 1000 + t, pix);
            // Smooth weights of the light direction, different per texture and view.
            const double w = 0.5 + 0.5 * std::cos((t + 1) * d.x + (0.7 * t + 0.3 * view) * d.y + 1.3 * t * d.z);
            v += w * tex * (d.z + 0.2) / (1.0 + t);
          }
          v += o_.noise * (hash_uniform(o_.seed + 7, view * 100000 + light, pix) - 0.5);
          im.at(x, y)[c] = static_cast<float>(v);
        }
    return im;
  }

 private:
  SyntheticOptions o_;
  BtfInfo info_;
  int fail_at_view_ = -1;
  int reads_ = 0;
  bool concurrent_ = false;
  mutable std::mutex threads_mutex_;
  std::set<std::thread::id> reader_threads_;
};

}  // namespace vkbtf::test
