// The installed-package consumer: the public headers and the static library without a GPU. Prints
// the library version, the size of the Bonn sampling and one CPU-evaluated generated image's size;
// exits non-zero if the image is not the requested size or holds a non-finite or negative value.
#include <cmath>
#include <cstdio>

#include "vkbtf/btf/directions.hpp"
#include "vkbtf/btf/generator/generator.hpp"
#include "vkbtf/core/error.hpp"
#include "vkbtf/vkbtf_version.hpp"

int main() {
  try {
    const vkbtf::DirectionSet dirs = vkbtf::bonn81();
    const vkbtf::ProceduralMaterial material(vkbtf::MaterialParams{"pebbles", 7, 16});
    const vkbtf::Image image = material.evaluate(dirs[0], dirs[dirs.size() - 1]);
    if (image.width != 16 || image.height != 16 || image.rgb.size() != 16u * 16u * 3u) {
      std::fprintf(stderr, "wrong image size %dx%d\n", image.width, image.height);
      return 1;
    }
    double sum = 0;
    for (const float v : image.rgb) {
      if (!std::isfinite(v) || v < 0) {
        std::fprintf(stderr, "bad radiance %g\n", static_cast<double>(v));
        return 1;
      }
      sum += v;
    }
    if (!(sum > 0)) {
      std::fprintf(stderr, "image is black\n");
      return 1;
    }
    std::printf("vkbtf %s\ndirections %zu\nimage %dx%d\n", vkbtf::kVersion, dirs.size(), image.width, image.height);
    return 0;
  } catch (const vkbtf::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
