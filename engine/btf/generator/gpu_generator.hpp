// The generator's GPU backend: the surface lattice, the bounce table and every light's direct and
// indirect maps live on the GPU; one submit per view marches its hits and shades all lights
// (generate_*.comp).
#pragma once
#include <memory>
#include <vector>

#include "btf/directions.hpp"
#include "btf/generator/layout.hpp"
#include "core/image.hpp"

namespace vkbtf::gpu {
class Context;
}

namespace vkbtf::generator {

class GpuGenerator {
 public:
  // Uploads the lattice and the bounce table (cpu_bounce_table; empty without a bounce) and
  // computes the direct and indirect maps of all `lights` (one submit).
  GpuGenerator(const gpu::Context& ctx, const SurfaceLattice& lattice, const std::vector<glm::vec4>& bounce_table,
               const GeneratorLayout& layout, const DirectionSet& lights);
  ~GpuGenerator();
  GpuGenerator(const GpuGenerator&) = delete;
  GpuGenerator& operator=(const GpuGenerator&) = delete;

  // The images of one view under every light, in light order.
  [[nodiscard]] std::vector<Image> render_view(const Direction& view);

 private:
  struct Resources;
  std::unique_ptr<Resources> r_;
};

}  // namespace vkbtf::generator
