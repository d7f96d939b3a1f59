// glTF 2.0 primitive assembly: attributes (plain, quantised, sparse or Draco-decoded), morph
// targets at their weights, skinning or the node transform, TRIANGLES / STRIP / FAN indices,
// angle-weighted normals where the file has none, the UVs and the node frames of the triplanar mapping.
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "io/gltf_assembly.hpp"
#include "io/gltf_draco.hpp"
#include "io/mesh_triplanar.hpp"

namespace vkbtf::gltf {

namespace {

constexpr std::initializer_list<Format> kPositionFormats = {
    {kFloat, 0}, {kByte, -1}, {kUnsignedByte, -1}, {kShort, -1}, {kUnsignedShort, -1}};
constexpr std::initializer_list<Format> kUnitFormats = {{kFloat, 0}, {kByte, 1}, {kShort, 1}};  // normals, tangents
constexpr std::initializer_list<Format> kUvFormats = {
    {kFloat, 0}, {kByte, -1}, {kUnsignedByte, -1}, {kShort, -1}, {kUnsignedShort, -1}};
constexpr std::initializer_list<Format> kDeltaFormats = {{kFloat, 0}, {kByte, -1}, {kShort, -1}};
constexpr std::initializer_list<Format> kJointFormats = {{kUnsignedByte, 0}, {kUnsignedShort, 0}};
constexpr std::initializer_list<Format> kWeightFormats = {{kFloat, 0}, {kUnsignedByte, 1}, {kUnsignedShort, 1}};

class PrimitiveReader {
 public:
  PrimitiveReader(Document& d, const json& prim, const std::string& where) : d_(d), prim_(prim), where_(where) {
    attributes_ = field(d, prim, where, "attributes", Kind::Object, true);
    if (const json* ext = field(d, prim, where, "extensions", Kind::Object)) {
      const auto it = ext->find("KHR_draco_mesh_compression");
      if (it != ext->end()) draco_ = decode_draco(d, *it, where + ".extensions.KHR_draco_mesh_compression");
    }
  }

  // The attribute `name` of `obj` (the primitive's attributes or a morph target), or nullopt.
  std::optional<std::vector<float>> read(const json& obj, const std::string& owner, const std::string& name, int comps,
                                         std::initializer_list<Format> formats, std::size_t vertices) const {
    const int index = index_field(d_, obj, owner, name.c_str(), "accessors");
    if (index < 0) return std::nullopt;
    const std::string what = owner + "." + name;
    const AccessorInfo a = accessor_info(d_, index);
    check_format(d_, a, what, comps, formats);
    std::vector<float> values;
    const DracoAttribute* da = nullptr;
    if (draco_ && &obj == attributes_) {
      const auto it = draco_->attributes.find(name);
      if (it != draco_->attributes.end()) da = &it->second;
    }
    if (da) {
      if (da->components != comps)
        d_.fail(what + ": the Draco attribute has " + std::to_string(da->components) + " components, expected " +
                std::to_string(comps));
      if (a.count != draco_->vertices)
        d_.fail(what + " (" + a.where + ") has count " + std::to_string(a.count) + " but the Draco data has " +
                std::to_string(draco_->vertices) + " vertices");
      values.resize(draco_->vertices * static_cast<std::size_t>(comps));
      const std::size_t elem = component_size(da->component_type) * static_cast<std::size_t>(comps);
      convert_components(da->bytes.data(), draco_->vertices, elem, da->component_type, comps, a.normalized,
                         values.data());
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
          d_.fail(what + ": decoded element " + std::to_string(i / comps) + " is NaN or infinite");
    } else {
      values = read_floats(d_, a, what);
    }
    if (vertices && values.size() != vertices * static_cast<std::size_t>(comps))
      d_.fail(what + " (" + a.where + ") has " + std::to_string(values.size() / comps) + " elements for " +
              std::to_string(vertices) + " positions");
    return values;
  }
  std::optional<std::vector<float>> attribute(const std::string& name, int comps, std::initializer_list<Format> formats,
                                              std::size_t vertices) const {
    return read(*attributes_, where_ + ".attributes", name, comps, formats, vertices);
  }

  // The primitive's vertex indices in file order (0, 1, 2, ... when it has none).
  std::vector<uint32_t> indices(std::size_t vertices) const {
    const int index = index_field(d_, prim_, where_, "indices", "accessors");
    std::vector<uint32_t> raw;
    if (draco_) {
      raw = draco_->indices;
      if (index >= 0 && accessor_info(d_, index).count != raw.size())
        d_.fail(where_ + ".indices: the accessor's count differs from the Draco data's " + std::to_string(raw.size()) +
                " indices");
    } else if (index >= 0) {
      raw = read_uints(d_, accessor_info(d_, index), where_ + ".indices");
    } else {
      raw.resize(vertices);
      for (std::size_t i = 0; i < vertices; ++i) raw[i] = static_cast<uint32_t>(i);
    }
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (raw[i] >= vertices)
        d_.fail(where_ + ".indices: index " + std::to_string(raw[i]) + " at position " + std::to_string(i) +
                " is out of range (" + std::to_string(vertices) + " vertices)");
    return raw;
  }

 private:
  Document& d_;
  const json& prim_;
  std::string where_;
  const json* attributes_ = nullptr;
  std::optional<DracoPrimitive> draco_;
};

std::vector<uint32_t> triangulate(const Document& d, std::vector<uint32_t> raw, int mode, const std::string& where) {
  if (mode == 4) {
    if (raw.size() % 3 != 0) d.fail(where + ": " + std::to_string(raw.size()) + " indices are not a multiple of 3");
    return raw;
  }
  std::vector<uint32_t> out;
  out.reserve(raw.size() > 2 ? (raw.size() - 2) * 3 : 0);
  for (std::size_t i = 2; i < raw.size(); ++i) {
    if (mode == 6) out.insert(out.end(), {raw[0], raw[i - 1], raw[i]});
    else if (i % 2 == 0) out.insert(out.end(), {raw[i - 2], raw[i - 1], raw[i]});
    else out.insert(out.end(), {raw[i - 1], raw[i - 2], raw[i]});
  }
  return out;
}

glm::dmat4 skin_matrix(const Document& d, const std::vector<glm::dmat4>& joints,
                       const std::vector<std::vector<float>>& j, const std::vector<std::vector<float>>& w,
                       std::size_t v, const std::string& where) {
  glm::dmat4 m(0.0);
  double total = 0;
  for (std::size_t s = 0; s < j.size(); ++s)
    for (std::size_t k = 0; k < 4; ++k) {
      const double weight = w[s][v * 4 + k];
      if (weight == 0) continue;
      const auto joint = static_cast<std::size_t>(j[s][v * 4 + k]);
      if (joint >= joints.size())
        d.fail(where + ".attributes.JOINTS_" + std::to_string(s) + ": vertex " + std::to_string(v) + " names joint " +
               std::to_string(joint) + " of a skin with " + std::to_string(joints.size()) + " joints");
      m += joints[joint] * weight;
      total += weight;
    }
  return total > 0 ? m / total : glm::dmat4(1.0);
}

}  // namespace

std::vector<glm::vec3> angle_weighted_normals(const std::vector<glm::vec3>& positions,
                                              const std::vector<uint32_t>& indices) {
  std::vector<glm::dvec3> acc(positions.size(), glm::dvec3(0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t i[3] = {indices[t], indices[t + 1], indices[t + 2]};
    const glm::dvec3 p[3] = {positions[i[0]], positions[i[1]], positions[i[2]]};
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(n);
    if (!(len > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double la = glm::length(a), lb = glm::length(b);
      if (!(la > 0) || !(lb > 0)) continue;
      const double angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
      acc[i[k]] += n * (angle / len);
    }
  }
  std::vector<glm::vec3> out(positions.size());
  for (std::size_t v = 0; v < acc.size(); ++v) {
    const double len = glm::length(acc[v]);
    out[v] = len > 0 ? glm::vec3(acc[v] / len) : glm::vec3(0, 0, 1);
  }
  return out;
}

void add_primitive(Document& d, const json& prim, const std::string& where, const Placement& place,
                   const MorphWeights& morph, MeshMapping mapping, Assembly& out) {
  const int mode = static_cast<int>(int_field(d, prim, where, "mode", 4, 0, 6));
  if (mode < 4) {
    ++out.skipped;
    return;
  }
  const PrimitiveReader r(d, prim, where);
  auto pos = r.attribute("POSITION", 3, kPositionFormats, 0);
  if (!pos) d.fail(where + " has no POSITION");
  const std::size_t n = pos->size() / 3;
  auto nrm = r.attribute("NORMAL", 3, kUnitFormats, n);
  auto tan = r.attribute("TANGENT", 4, kUnitFormats, n);
  const auto uv = r.attribute("TEXCOORD_0", 2, kUvFormats, n);
  if (!uv && mapping == MeshMapping::Uv) d.fail(where + ": mesh has no TEXCOORD_0 (UVs), which BTF rendering needs");
  if (!uv) ++out.without_uv;

  // Morph targets at their weights.
  const json* targets = field(d, prim, where, "targets", Kind::Array);
  const std::size_t target_count = targets ? targets->size() : 0;
  if (!morph.weights.empty() && morph.weights.size() != target_count)
    d.fail(morph.where + " has " + std::to_string(morph.weights.size()) + " weights but " + where + " has " +
           std::to_string(target_count) + " morph targets");
  for (std::size_t t = 0; t < target_count && !morph.weights.empty(); ++t) {
    const std::string tw = where + ".targets[" + std::to_string(t) + "]";
    const json& target = (*targets)[t];
    if (!target.is_object()) d.fail(tw + ": expected an object");
    const auto w = static_cast<float>(morph.weights[t]);
    auto add = [&](std::vector<float>* base, const char* name, int comps) {
      const auto delta = r.read(target, tw, name, 3, kDeltaFormats, n);
      if (!delta || !base || w == 0) return;
      for (std::size_t v = 0; v < n; ++v)
        for (std::size_t c = 0; c < 3; ++c) (*base)[v * static_cast<std::size_t>(comps) + c] += w * (*delta)[v * 3 + c];
    };
    add(&*pos, "POSITION", 3);
    add(nrm ? &*nrm : nullptr, "NORMAL", 3);
    add(tan ? &*tan : nullptr, "TANGENT", 4);
  }

  // Skin weights (every JOINTS_n / WEIGHTS_n pair).
  std::vector<std::vector<float>> joints, weights;
  if (place.joints)
    for (int s = 0;; ++s) {
      auto j = r.attribute("JOINTS_" + std::to_string(s), 4, kJointFormats, n);
      auto w = r.attribute("WEIGHTS_" + std::to_string(s), 4, kWeightFormats, n);
      if (!j && !w) break;
      if (!j || !w)
        d.fail(where + ": JOINTS_" + std::to_string(s) + " and WEIGHTS_" + std::to_string(s) + " come in pairs");
      joints.push_back(std::move(*j));
      weights.push_back(std::move(*w));
    }
  if (place.joints && joints.empty()) d.fail(where + " belongs to a skinned node but has no JOINTS_0 / WEIGHTS_0");

  std::vector<glm::vec3> local(n);
  for (std::size_t v = 0; v < n; ++v) local[v] = {(*pos)[3 * v], (*pos)[3 * v + 1], (*pos)[3 * v + 2]};
  std::vector<uint32_t> tris = triangulate(d, r.indices(n), mode, where);
  const glm::dmat3 linear(place.world);
  const bool mirrored = !place.joints && glm::determinant(linear) < 0;
  if (mirrored)
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) std::swap(tris[t + 1], tris[t + 2]);

  // World attributes.
  std::vector<glm::vec3> world_pos(n), world_nrm(nrm ? n : 0);
  std::vector<glm::vec4> world_tan(tan ? n : 0);
  std::vector<glm::vec3> node_pos(n);
  std::vector<glm::vec4> node_rot(n);
  const NodeFrame node = node_frame(linear);
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
  for (std::size_t v = 0; v < n; ++v) {
    const glm::dmat4 m = place.joints ? skin_matrix(d, *place.joints, joints, weights, v, where) : place.world;
    const glm::dmat3 l(m);
    const glm::dmat3 nm = place.joints ? glm::transpose(glm::inverse(l)) : normal_matrix;
    world_pos[v] = glm::vec3(m * glm::dvec4(glm::dvec3(local[v]), 1.0));
    const NodeFrame f = place.joints ? node_frame(l) : node;
    node_pos[v] = f.mirror_x ? glm::vec3(-local[v].x, local[v].y, local[v].z) : local[v];
    node_rot[v] = f.rotation;
    if (nrm) {
      const glm::dvec3 nv = nm * glm::dvec3((*nrm)[3 * v], (*nrm)[3 * v + 1], (*nrm)[3 * v + 2]);
      const double len = glm::length(nv);
      if (!(len > 0) || !std::isfinite(len))
        d.fail(where + ".attributes.NORMAL: normal " + std::to_string(v) + " is zero or not finite");
      world_nrm[v] = glm::vec3(nv / len);
    }
    if (!world_tan.empty()) {
      const glm::dvec3 t = l * glm::dvec3((*tan)[4 * v], (*tan)[4 * v + 1], (*tan)[4 * v + 2]);
      world_tan[v] = glm::vec4(glm::vec3(t), (*tan)[4 * v + 3] < 0 ? -1.0f : 1.0f);
    }
    if (!std::isfinite(world_pos[v].x) || !std::isfinite(world_pos[v].y) || !std::isfinite(world_pos[v].z))
      d.fail(where + ": vertex " + std::to_string(v) + " is not finite after its transform");
  }
  if (!nrm) world_nrm = angle_weighted_normals(world_pos, tris);

  Mesh& m = out.mesh;
  const std::size_t base = m.positions.size();
  if (base + n > 0xffffffffu) d.fail("more than 2^32 vertices");
  m.positions.insert(m.positions.end(), world_pos.begin(), world_pos.end());
  m.normals.insert(m.normals.end(), world_nrm.begin(), world_nrm.end());
  m.node_positions.insert(m.node_positions.end(), node_pos.begin(), node_pos.end());
  m.node_rotations.insert(m.node_rotations.end(), node_rot.begin(), node_rot.end());
  if (uv)
    for (std::size_t v = 0; v < n; ++v) m.uvs.push_back({(*uv)[2 * v], (*uv)[2 * v + 1]});
  else m.uvs.insert(m.uvs.end(), n, glm::vec2(0));
  if (tan) m.tangents.insert(m.tangents.end(), world_tan.begin(), world_tan.end());
  else m.tangents.insert(m.tangents.end(), n, glm::vec4(0));
  out.keep_tangent.insert(out.keep_tangent.end(), n, tan ? 1 : 0);
  for (uint32_t i : tris) m.indices.push_back(static_cast<uint32_t>(base) + i);
}

}  // namespace vkbtf::gltf
