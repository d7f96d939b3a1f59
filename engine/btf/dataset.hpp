// The dataset interface every stage reads BTFs through: a description (sizes, both direction
// sets) and one view at a time, so no stage needs the whole BTF in memory.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "btf/directions.hpp"
#include "core/image.hpp"

namespace vkbtf {

struct BtfInfo {
  int width = 0;
  int height = 0;
  DirectionSet views;
  DirectionSet lights;
  std::string source;          // what it was read from (a path, or "generated:knit seed 1")
  double texel_size_mm = 0.0;  // physical size of one texel on the sample, in mm; 0: unknown

  [[nodiscard]] std::size_t image_count() const { return views.size() * lights.size(); }
  [[nodiscard]] std::size_t texels() const { return static_cast<std::size_t>(width) * height; }
};

// Values are linear RGB radiance per unit irradiance (docs/design.md §2).
class BtfSource {
 public:
  virtual ~BtfSource() = default;
  [[nodiscard]] virtual const BtfInfo& info() const = 0;
  // The images of view `view` under every light, in the order of info().lights.
  [[nodiscard]] virtual std::vector<Image> read_view(std::size_t view) = 0;
  // One image; the default reads the whole view.
  [[nodiscard]] virtual Image read_image(std::size_t view, std::size_t light);
  // True when read_view may be called from a thread other than the caller's while the caller goes
  // on with other work, one call at a time (what a reader that decodes the next view ahead needs):
  // file readers. False (the default) where it must not, e.g. a source that submits to the GPU
  // device its consumer also uses.
  [[nodiscard]] virtual bool concurrent_reads() const { return false; }
};

// Receives a BTF one view at a time, in any order; finish() makes the output whole (atomically).
class BtfSink {
 public:
  virtual ~BtfSink() = default;
  virtual void write_view(std::size_t view, const std::vector<Image>& images) = 0;
  virtual void finish() = 0;
};

}  // namespace vkbtf
