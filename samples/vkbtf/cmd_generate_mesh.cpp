// `vkbtf generate-mesh`: writes the procedural vase as a binary glTF file, the mesh in its node's
// space and the node turned 15° about +Y, so loading it exercises the node transform as a real
// asset would; prints the triangle count.
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/gltf_write.hpp"
#include "io/mesh_vase.hpp"

namespace vkbtf::cli {

int run_generate_mesh(const GenerateMeshOptions& o) {
  const std::string ext = std::filesystem::path(o.out).extension().string();
  VKBTF_CHECK(ext == ".glb" || ext == ".GLB", o.out << ": generate-mesh writes binary glTF (.glb)");
  const Mesh vase = make_vase_mesh(o.around, o.along);
  GlbNode node;
  node.rotation = {0, 0.1305261922, 0, 0.9914448614};  // 15° about +Y
  write_glb(vase, o.out, node);
  std::printf("%s: vase, %zu triangles, %zu vertices, 0.30 m tall on +Y\n", o.out.c_str(), vase.triangle_count(),
              vase.vertex_count());
  return 0;
}

}  // namespace vkbtf::cli
