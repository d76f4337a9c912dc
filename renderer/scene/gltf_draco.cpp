#include "scene/gltf_compression.h"

#include <cstring>
#include <string>

#include "scene/gltf_buffers.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

#ifdef VKPHONG_HAVE_DRACO
#include <draco/compression/decode.h>
#endif

namespace vkphong {

bool have_draco() {
#ifdef VKPHONG_HAVE_DRACO
  return true;
#else
  return false;
#endif
}

#ifdef VKPHONG_HAVE_DRACO
namespace {

// A new tightly packed bufferView over a new buffer holding `bytes`.
int append_view(tinygltf::Model& model, std::vector<unsigned char> bytes, const std::string& name) {
  tinygltf::Buffer b;
  b.name = name;
  b.data = std::move(bytes);
  tinygltf::BufferView v;
  v.buffer = int(model.buffers.size());
  v.byteLength = b.data.size();
  model.buffers.push_back(std::move(b));
  model.bufferViews.push_back(v);
  return int(model.bufferViews.size() - 1);
}

template <typename T>
void convert_attribute(const draco::PointAttribute& pa, size_t points, int comps, std::vector<unsigned char>& out) {
  out.resize(points * size_t(comps) * sizeof(T));
  T value[16] = {};
  for (size_t i = 0; i < points; ++i) {
    if (!pa.ConvertValue<T>(pa.mapped_index(draco::PointIndex(uint32_t(i))), int8_t(comps), value))
      fail(ErrorKind::Input, "the decoded attribute cannot be converted to the accessor's type");
    std::memcpy(out.data() + i * size_t(comps) * sizeof(T), value, size_t(comps) * sizeof(T));
  }
}

void rewrite_accessor(tinygltf::Model& model, int index, const draco::PointAttribute& pa, size_t points,
                      const std::string& at) {
  if (index < 0 || size_t(index) >= model.accessors.size()) fail(ErrorKind::Input, at + ": the accessor does not exist");
  tinygltf::Accessor& a = model.accessors[size_t(index)];
  const std::string aat = "accessors[" + std::to_string(index) + "]";
  if (a.count != points)
    fail(ErrorKind::Input, aat + ": count " + std::to_string(a.count) + ", but the Draco data decodes to " +
                               std::to_string(points) + " points");
  const int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (comps < 1 || comps > 16) fail(ErrorKind::Input, aat + ": not a vertex attribute type");
  std::vector<unsigned char> bytes;
  try {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: convert_attribute<float>(pa, points, comps, bytes); break;
      case TINYGLTF_COMPONENT_TYPE_BYTE: convert_attribute<int8_t>(pa, points, comps, bytes); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: convert_attribute<uint8_t>(pa, points, comps, bytes); break;
      case TINYGLTF_COMPONENT_TYPE_SHORT: convert_attribute<int16_t>(pa, points, comps, bytes); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: convert_attribute<uint16_t>(pa, points, comps, bytes); break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: convert_attribute<uint32_t>(pa, points, comps, bytes); break;
      default: fail(ErrorKind::Input, "unsupported componentType");
    }
  } catch (const Error& e) {
    fail(ErrorKind::Input, aat + ": " + e.what());
  }
  a.bufferView = append_view(model, std::move(bytes), "vkphong: Draco " + aat);
  a.byteOffset = 0;
  a.sparse.isSparse = false;
}

void rewrite_indices(tinygltf::Model& model, tinygltf::Primitive& prim, const draco::Mesh& mesh, const std::string& at) {
  const size_t n = size_t(mesh.num_faces()) * 3;
  if (prim.indices < 0) {
    tinygltf::Accessor a;
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = n;
    prim.indices = int(model.accessors.size());
    model.accessors.push_back(a);
  }
  if (size_t(prim.indices) >= model.accessors.size()) fail(ErrorKind::Input, at + ".indices: the accessor does not exist");
  tinygltf::Accessor& a = model.accessors[size_t(prim.indices)];
  const std::string aat = "accessors[" + std::to_string(prim.indices) + "]";
  if (a.count != n)
    fail(ErrorKind::Input, aat + ": count " + std::to_string(a.count) + ", but the Draco data has " + std::to_string(n) +
                               " indices");
  const size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1
                      : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 4;
  const uint64_t max = size == 4 ? 0xffffffffu : (uint64_t(1) << (8 * size)) - 1;
  std::vector<unsigned char> bytes(n * size);
  for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.face(draco::FaceIndex(f))[k].value();
      if (v > max) fail(ErrorKind::Input, aat + ": a Draco index does not fit the accessor's componentType");
      std::memcpy(bytes.data() + (size_t(f) * 3 + size_t(k)) * size, &v, size);  // little-endian
    }
  a.bufferView = append_view(model, std::move(bytes), "vkphong: Draco " + aat);
  a.byteOffset = 0;
}

}  // namespace
#endif

void decode_draco_primitives(tinygltf::Model& model) {
  for (size_t m = 0; m < model.meshes.size(); ++m)
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      tinygltf::Primitive& prim = model.meshes[m].primitives[p];
      auto it = prim.extensions.find("KHR_draco_mesh_compression");
      if (it == prim.extensions.end()) continue;
      const std::string at = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      const std::string eat = at + ".extensions.KHR_draco_mesh_compression";
#ifndef VKPHONG_HAVE_DRACO
      fail(ErrorKind::Input, eat + ": this build of vkphong has no Draco decoder");
#else
      const tinygltf::Value& ext = it->second;
      if (!ext.IsObject() || !ext.Has("bufferView") || !ext.Get("bufferView").IsInt())
        fail(ErrorKind::Input, eat + ".bufferView: expected a bufferView index");
      if (!ext.Has("attributes") || !ext.Get("attributes").IsObject())
        fail(ErrorKind::Input, eat + ".attributes: expected an object");
      const ByteSpan src = buffer_view_bytes(model, ext.Get("bufferView").Get<int>(), eat);
      draco::DecoderBuffer buffer;
      buffer.Init(reinterpret_cast<const char*>(src.data), src.size);
      draco::Decoder decoder;
      auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
      if (!decoded.ok())
        fail(ErrorKind::Input, eat + ": the Draco data cannot be decoded (" + printable(decoded.status().error_msg_string()) + ")");
      const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
      const size_t points = mesh->num_points();
      const tinygltf::Value& attrs = ext.Get("attributes");
      for (const std::string& name : attrs.Keys()) {
        auto target = prim.attributes.find(name);
        if (target == prim.attributes.end()) continue;  // decoded but not listed: nothing reads it
        const tinygltf::Value& id = attrs.Get(name);
        const draco::PointAttribute* pa = id.IsInt() && id.Get<int>() >= 0
                                              ? mesh->GetAttributeByUniqueId(uint32_t(id.Get<int>())) : nullptr;
        if (!pa) fail(ErrorKind::Input, eat + ".attributes." + printable(name) + ": no such attribute in the Draco data");
        rewrite_accessor(model, target->second, *pa, points, at + ".attributes." + printable(name));
      }
      rewrite_indices(model, prim, *mesh, at);
      prim.extensions.erase(it);
#endif
    }
}

}  // namespace vkphong
