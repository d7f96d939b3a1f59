// glTF 2.0 extensions: the extensionsRequired check (geometry extensions decoded, texture- and
// material-only ones noted and ignored, any other refused by name), EXT_meshopt_compression
// buffer views (meshoptimizer) and KHR_draco_mesh_compression primitives (Draco).
#include <iostream>

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include "io/gltf_document.hpp"
#include "io/gltf_draco.hpp"

namespace vkbtf::gltf {

namespace {

bool texture_or_material_only(const std::string& name) {
  return name == "KHR_texture_transform" || name == "KHR_texture_basisu" || name == "EXT_texture_webp" ||
         name == "EXT_texture_avif" || name.rfind("KHR_materials_", 0) == 0;
}

int draco_component_type(draco::DataType t) {
  switch (t) {
    case draco::DT_INT8: return kByte;
    case draco::DT_UINT8: return kUnsignedByte;
    case draco::DT_INT16: return kShort;
    case draco::DT_UINT16: return kUnsignedShort;
    case draco::DT_UINT32: return kUnsignedInt;
    case draco::DT_FLOAT32: return kFloat;
    default: return 0;
  }
}

}  // namespace

void check_required_extensions(const Document& d, const MeshLoadOptions& options) {
  const json* required = field(d, d.root, "", "extensionsRequired", Kind::Array);
  if (!required) return;
  for (std::size_t i = 0; i < required->size(); ++i) {
    const json& e = (*required)[i];
    if (!e.is_string())
      d.fail("extensionsRequired[" + std::to_string(i) + "]: expected a string, found " + e.type_name());
    const std::string name = e.get<std::string>();
    if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" || name == "KHR_mesh_quantization")
      continue;
    if (texture_or_material_only(name)) {
      const std::string note = "required extension " + name +
                               " concerns only textures or materials, which vkbtf ignores (it draws its own BTF)";
      if (options.notes) options.notes->push_back(note);
      else std::cerr << d.path.string() << ": note: " << note << "\n";
      continue;
    }
    if (name == "KHR_meshopt_compression")
      d.fail(
          "the file requires KHR_meshopt_compression, which this build's meshoptimizer (0.18) predates; "
          "EXT_meshopt_compression is supported");
    d.fail("the file requires the extension " + name +
           ", which vkbtf does not support (supported: KHR_draco_mesh_compression, EXT_meshopt_compression, "
           "KHR_mesh_quantization, and texture- or material-only extensions, which are ignored)");
  }
}

void decode_meshopt_view(Document& d, int view, const json& ext, const std::string& vw) {
  const std::string w = vw + ".extensions.EXT_meshopt_compression";
  if (!ext.is_object()) d.fail(w + ": expected an object");
  const int buffer = index_field(d, ext, w, "buffer", "buffers", true);
  const auto offset = static_cast<std::size_t>(int_field(d, ext, w, "byteOffset", 0, 0, int64_t{1} << 40));
  const auto length = static_cast<std::size_t>(int_field(d, ext, w, "byteLength", 0, 1, int64_t{1} << 40, true));
  const auto stride = static_cast<std::size_t>(int_field(d, ext, w, "byteStride", 0, 1, 256, true));
  const auto count = static_cast<std::size_t>(int_field(d, ext, w, "count", 0, 1, int64_t{1} << 31, true));
  const std::string mode = field(d, ext, w, "mode", Kind::String, true)->get<std::string>();
  const json* filter_field = field(d, ext, w, "filter", Kind::String);
  const std::string filter = filter_field ? filter_field->get<std::string>() : "NONE";
  const std::vector<uint8_t>& data = d.buffers[static_cast<std::size_t>(buffer)];
  if (offset > data.size() || length > data.size() - offset)
    d.fail(w + ": " + std::to_string(length) + " bytes at " + std::to_string(offset) + " run past the end of buffers[" +
           std::to_string(buffer) + "] (" + std::to_string(data.size()) + " bytes)");
  const unsigned char* src = data.data() + offset;
  const json& bv = d.element("bufferViews", static_cast<std::size_t>(view));
  const auto view_length = static_cast<std::size_t>(int_field(d, bv, vw, "byteLength", 0, 1, int64_t{1} << 40, true));
  if (count * stride != view_length)
    d.fail(w + ": count " + std::to_string(count) + " × byteStride " + std::to_string(stride) +
           " differs from the buffer view's byteLength " + std::to_string(view_length));
  if (count * stride > (std::size_t{1} << 30)) d.fail(w + ": more than 1 GiB of decoded data");
  std::vector<uint8_t> out(count * stride);
  int rc = 0;
  if (mode == "ATTRIBUTES") {
    if (stride % 4 != 0) d.fail(w + ".byteStride: " + std::to_string(stride) + " is not a multiple of 4");
    rc = meshopt_decodeVertexBuffer(out.data(), count, stride, src, length);
    if (rc == 0 && filter == "OCTAHEDRAL") {
      if (stride != 4 && stride != 8) d.fail(w + ": the OCTAHEDRAL filter needs byteStride 4 or 8");
      meshopt_decodeFilterOct(out.data(), count, stride);
    } else if (rc == 0 && filter == "QUATERNION") {
      if (stride != 8) d.fail(w + ": the QUATERNION filter needs byteStride 8");
      meshopt_decodeFilterQuat(out.data(), count, stride);
    } else if (rc == 0 && filter == "EXPONENTIAL") {
      meshopt_decodeFilterExp(out.data(), count, stride);
    } else if (filter != "NONE") {
      d.fail(w + ".filter: \"" + filter + "\" is not a meshopt filter");
    }
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (stride != 2 && stride != 4) d.fail(w + ".byteStride: " + std::to_string(stride) + " is not 2 or 4 for indices");
    if (filter != "NONE") d.fail(w + ".filter: index data takes no filter");
    if (mode == "TRIANGLES") {
      if (count % 3 != 0) d.fail(w + ".count: " + std::to_string(count) + " is not a multiple of 3 for TRIANGLES");
      rc = meshopt_decodeIndexBuffer(out.data(), count, stride, src, length);
    } else {
      rc = meshopt_decodeIndexSequence(out.data(), count, stride, src, length);
    }
  } else {
    d.fail(w + ".mode: \"" + mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES");
  }
  if (rc != 0) d.fail(w + ": the compressed data does not decode (meshoptimizer error " + std::to_string(rc) + ")");
  d.decoded_views[static_cast<std::size_t>(view)] = std::move(out);
}

DracoPrimitive decode_draco(Document& d, const json& ext, const std::string& w) {
  if (!ext.is_object()) d.fail(w + ": expected an object");
  const int view = index_field(d, ext, w, "bufferView", "bufferViews", true);
  const json* attributes = field(d, ext, w, "attributes", Kind::Object, true);
  const ViewBytes bytes = view_bytes(d, view, w);
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.bytes.data()), bytes.bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) d.fail(w + ": the Draco data does not decode (" + decoded.status().error_msg_string() + ")");
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (!mesh) d.fail(w + ": the Draco data holds no mesh");
  DracoPrimitive out;
  out.vertices = mesh->num_points();
  out.indices.resize(std::size_t{mesh->num_faces()} * 3);
  for (uint32_t f = 0; f < mesh->num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) out.indices[std::size_t{f} * 3 + static_cast<std::size_t>(k)] = face[k].value();
  }
  for (const auto& [name, id] : attributes->items()) {
    const std::string aw = w + ".attributes." + name;
    if (!id.is_number_integer() || id.get<int64_t>() < 0) d.fail(aw + ": expected a Draco attribute id");
    const draco::PointAttribute* att = mesh->GetAttributeByUniqueId(static_cast<uint32_t>(id.get<int64_t>()));
    if (!att) d.fail(aw + ": the Draco data has no attribute with id " + id.dump());
    const int type = draco_component_type(att->data_type());
    const int comps = att->num_components();
    if (type == 0 || comps < 1 || comps > 4) d.fail(aw + ": the Draco attribute has an unsupported data type");
    DracoAttribute& a = out.attributes[name];
    a.component_type = type;
    a.components = comps;
    const std::size_t elem = component_size(type) * static_cast<std::size_t>(comps);
    a.bytes.resize(elem * out.vertices);
    for (uint32_t p = 0; p < out.vertices; ++p)
      att->GetValue(att->mapped_index(draco::PointIndex(p)), a.bytes.data() + elem * p);
  }
  return out;
}

}  // namespace vkbtf::gltf
