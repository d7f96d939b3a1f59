// glTF 2.0 loading, the scene level: node transforms (matrix or TRS), the node forest (one
// parent per node, no cycles, scene nodes are roots), the default scene's traversal, skins
// (joint matrices from the joints' global transforms) and morph weights, then tangents.
#include "io/gltf_mesh.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.hpp"
#include "io/gltf_assembly.hpp"

namespace vkbtf {

namespace gltf {
namespace {

class SceneReader {
 public:
  SceneReader(Document& d, const MeshLoadOptions& options) : d_(d), options_(options) {
    const std::size_t n = d.array("nodes").size();
    parent_.assign(n, -1);
    global_.resize(n);
    state_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string w = "nodes[" + std::to_string(i) + "]";
      const json& node = d.element("nodes", i);
      const json* children = field(d, node, w, "children", Kind::Array);
      if (!children) continue;
      for (std::size_t c = 0; c < children->size(); ++c) {
        const json& child = (*children)[c];
        const std::string cw = w + ".children[" + std::to_string(c) + "]";
        if (!child.is_number_integer() || child.get<int64_t>() < 0 || child.get<int64_t>() >= static_cast<int64_t>(n))
          d.fail(cw + ": " + child.dump() + " is not a node index (" + std::to_string(n) + " nodes)");
        const auto ci = static_cast<std::size_t>(child.get<int64_t>());
        if (ci == i) d.fail(cw + ": the node is its own child (the node hierarchy has a cycle)");
        if (parent_[ci] >= 0)
          d.fail(cw + ": nodes[" + std::to_string(ci) + "] is already a child of nodes[" + std::to_string(parent_[ci]) +
                 "]");
        parent_[ci] = static_cast<int>(i);
      }
    }
    for (std::size_t i = 0; i < n; ++i) (void)global(static_cast<int>(i));
  }

  Mesh read() {
    const json& scenes = d_.array("scenes");
    if (!scenes.empty()) {
      const int s = std::max(0, index_field(d_, d_.root, "", "scene", "scenes"));
      const std::string sw = "scenes[" + std::to_string(s) + "]";
      const json& scene = d_.element("scenes", static_cast<std::size_t>(s));
      const json* roots = field(d_, scene, sw, "nodes", Kind::Array);
      for (std::size_t r = 0; roots && r < roots->size(); ++r) {
        const std::string rw = sw + ".nodes[" + std::to_string(r) + "]";
        const json& root = (*roots)[r];
        if (!root.is_number_integer() || root.get<int64_t>() < 0 ||
            root.get<int64_t>() >= static_cast<int64_t>(parent_.size()))
          d_.fail(rw + ": " + root.dump() + " is not a node index (" + std::to_string(parent_.size()) + " nodes)");
        const int ri = static_cast<int>(root.get<int64_t>());
        if (parent_[static_cast<std::size_t>(ri)] >= 0)
          d_.fail(rw + ": nodes[" + std::to_string(ri) + "] is not a root node (it is a child of nodes[" +
                  std::to_string(parent_[static_cast<std::size_t>(ri)]) + "])");
        draw_tree(ri);
      }
    } else {  // no scene: every mesh once, untransformed
      for (std::size_t m = 0; m < d_.array("meshes").size(); ++m) add_mesh(static_cast<int>(m), Placement{}, {});
    }
    Mesh& mesh = out_.mesh;
    mesh.name = d_.path.stem().string();
    if (mesh.indices.empty())
      d_.fail("no triangles in the default scene (" + std::to_string(out_.skipped) +
              " point or line primitives skipped)");
    if (options_.mapping == MeshMapping::Triplanar || out_.without_uv > 0) {
      mesh.uvs.clear();  // the triplanar mapping for the whole mesh
      mesh.tangents.clear();
    } else {
      mesh.node_positions.clear();
      mesh.node_rotations.clear();
      generate_tangents(mesh, &out_.keep_tangent);
    }
    validate_mesh(mesh, d_.path.string());
    return std::move(mesh);
  }

 private:
  glm::dmat4 local(int i) const {
    const std::string w = "nodes[" + std::to_string(i) + "]";
    const json& node = d_.element("nodes", static_cast<std::size_t>(i));
    const std::vector<double> matrix = numbers_field(d_, node, w, "matrix", 16);
    const std::vector<double> t = numbers_field(d_, node, w, "translation", 3);
    const std::vector<double> r = numbers_field(d_, node, w, "rotation", 4);
    const std::vector<double> s = numbers_field(d_, node, w, "scale", 3);
    if (!matrix.empty()) return glm::make_mat4(matrix.data());
    glm::dmat4 m(1.0);
    if (!t.empty()) m[3] = glm::dvec4(t[0], t[1], t[2], 1.0);
    if (!r.empty()) {
      const glm::dquat q(r[3], r[0], r[1], r[2]);  // glTF stores x, y, z, w
      const double len = glm::length(q);
      if (!(len > 1e-6)) d_.fail(w + ".rotation: the quaternion has zero length");
      m = m * glm::mat4_cast(q / len);
    }
    if (!s.empty())
      m = m * glm::dmat4(glm::dvec4(s[0], 0, 0, 0), glm::dvec4(0, s[1], 0, 0), glm::dvec4(0, 0, s[2], 0),
                         glm::dvec4(0, 0, 0, 1));
    return m;
  }

  // The node's global transform; walks up the parents without recursion, so deep trees and cycles
  // are errors rather than stack overflows.
  const glm::dmat4& global(int i) {
    std::vector<int> chain;
    for (int k = i; k >= 0 && state_[static_cast<std::size_t>(k)] != 2; k = parent_[static_cast<std::size_t>(k)]) {
      if (state_[static_cast<std::size_t>(k)] == 1)
        d_.fail("nodes[" + std::to_string(k) + "] is its own ancestor (the node hierarchy has a cycle)");
      state_[static_cast<std::size_t>(k)] = 1;
      chain.push_back(k);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const auto k = static_cast<std::size_t>(*it);
      const int p = parent_[k];
      global_[k] = p >= 0 ? global_[static_cast<std::size_t>(p)] * local(*it) : local(*it);
      state_[k] = 2;
    }
    return global_[static_cast<std::size_t>(i)];
  }

  void draw_tree(int root) {
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      draw_node(i);
      const json& node = d_.element("nodes", static_cast<std::size_t>(i));
      if (const json* children = node.contains("children") ? &node["children"] : nullptr)
        for (const json& c : *children) stack.push_back(static_cast<int>(c.get<int64_t>()));
    }
  }

  void draw_node(int i) {
    const std::string w = "nodes[" + std::to_string(i) + "]";
    const json& node = d_.element("nodes", static_cast<std::size_t>(i));
    const int mesh = index_field(d_, node, w, "mesh", "meshes");
    if (mesh < 0) return;
    MorphWeights morph;
    morph.weights = numbers_field(d_, node, w, "weights", 0);
    morph.where = w + ".weights";
    if (morph.weights.empty()) {
      const std::string mw = "meshes[" + std::to_string(mesh) + "]";
      morph.weights = numbers_field(d_, d_.element("meshes", static_cast<std::size_t>(mesh)), mw, "weights", 0);
      morph.where = mw + ".weights";
    }
    Placement place;
    place.world = global_[static_cast<std::size_t>(i)];
    const int skin = index_field(d_, node, w, "skin", "skins");
    std::vector<glm::dmat4> joints;
    if (skin >= 0) {
      joints = joint_matrices(skin);
      place.joints = &joints;
    }
    add_mesh(mesh, place, morph);
  }

  std::vector<glm::dmat4> joint_matrices(int skin) {
    const std::string w = "skins[" + std::to_string(skin) + "]";
    const json& s = d_.element("skins", static_cast<std::size_t>(skin));
    const json* joints = field(d_, s, w, "joints", Kind::Array, true);
    if (joints->empty()) d_.fail(w + ".joints is empty");
    std::vector<glm::dmat4> out(joints->size(), glm::dmat4(1.0));
    const int ibm = index_field(d_, s, w, "inverseBindMatrices", "accessors");
    std::vector<float> inverse_bind;
    if (ibm >= 0) {
      const AccessorInfo a = accessor_info(d_, ibm);
      check_format(d_, a, w + ".inverseBindMatrices", 16, {{kFloat, 0}});
      if (a.count < joints->size())
        d_.fail(w + ".inverseBindMatrices: " + std::to_string(a.count) + " matrices for " +
                std::to_string(joints->size()) + " joints");
      inverse_bind = read_floats(d_, a, w + ".inverseBindMatrices");
    }
    for (std::size_t j = 0; j < joints->size(); ++j) {
      const json& node = (*joints)[j];
      if (!node.is_number_integer() || node.get<int64_t>() < 0 ||
          node.get<int64_t>() >= static_cast<int64_t>(parent_.size()))
        d_.fail(w + ".joints[" + std::to_string(j) + "]: " + node.dump() + " is not a node index");
      glm::dmat4 ib(1.0);
      if (!inverse_bind.empty()) ib = glm::dmat4(glm::make_mat4(inverse_bind.data() + 16 * j));
      out[j] = global_[static_cast<std::size_t>(node.get<int64_t>())] * ib;
    }
    return out;
  }

  void add_mesh(int mesh_index, const Placement& place, const MorphWeights& morph) {
    const std::string w = "meshes[" + std::to_string(mesh_index) + "]";
    const json& mesh = d_.element("meshes", static_cast<std::size_t>(mesh_index));
    const json* prims = field(d_, mesh, w, "primitives", Kind::Array, true);
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const std::string pw = w + ".primitives[" + std::to_string(p) + "]";
      if (!(*prims)[p].is_object()) d_.fail(pw + ": expected an object");
      add_primitive(d_, (*prims)[p], pw, place, morph, options_.mapping, out_);
    }
  }

  Document& d_;
  const MeshLoadOptions& options_;
  std::vector<int> parent_;
  std::vector<glm::dmat4> global_;
  std::vector<char> state_;  // 0 not computed, 1 on the current chain, 2 done
  Assembly out_;
};

}  // namespace
}  // namespace gltf

Mesh load_gltf_mesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  gltf::Document d = gltf::read_document(path, options);
  return gltf::SceneReader(d, options).read();
}

Mesh load_gltf_mesh(const std::filesystem::path& path) { return load_gltf_mesh(path, MeshLoadOptions{}); }

}  // namespace vkbtf
