// `vkbtf generate-env`: writes one of the project's procedural environments (a sky with a sun, a
// three-light studio; render/environment.hpp) as a float OpenEXR map, atomically.
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"
#include "render/environment.hpp"

namespace vkbtf::cli {

int run_generate_env(const GenerateEnvOptions& o) {
  const std::string ext = std::filesystem::path(o.out).extension().string();
  VKBTF_CHECK(ext == ".exr" || ext == ".EXR", o.out << ": generate-env writes OpenEXR (.exr)");
  VKBTF_CHECK(o.width % 2 == 0, "generate-env: --width must be even (the map is 2:1), got " << o.width);
  const Image map = render::generate_environment(o.kind, o.width);
  AtomicOutput output{std::filesystem::path(o.out)};
  write_exr(output.temp_path(), map);
  output.commit();
  std::printf("%s: %s environment, %d x %d\n", o.out.c_str(), o.kind.c_str(), map.width, map.height);
  return 0;
}

}  // namespace vkbtf::cli
