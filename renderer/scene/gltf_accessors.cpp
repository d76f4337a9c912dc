#include "scene/gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "scene/gltf_buffers.h"
#include "scene/gltf_document.h"
#include "util/error.h"

namespace vkphong {
namespace {

std::string where(int index) { return "accessors[" + std::to_string(index) + "]"; }

size_t component_size(int type, const std::string& at) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: fail(ErrorKind::Input, at + ": unsupported componentType " + std::to_string(type));
  }
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;  // skins' inverseBindMatrices (float: no column padding)
    default: return 0;  // other matrices are not data vkphong reads
  }
}

// One component as a float, with glTF's normalized-integer rules.
float decode(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : float(p[0]);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v; std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v; std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v; std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return float(v); }
  }
  return 0.0f;
}

uint32_t decode_index(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    default: { uint32_t v; std::memcpy(&v, p, 4); return v; }
  }
}

// A checked view of `count` elements of `element_bytes` each, `stride` apart,
// starting `offset` bytes into bufferViews[view].
struct ElementView {
  const unsigned char* base = nullptr;
  size_t stride = 0;
};

ElementView view_elements(const tinygltf::Model& model, int view_index, size_t offset, size_t count,
                          size_t element_bytes, size_t natural_stride, const std::string& at) {
  const ByteSpan bytes = buffer_view_bytes(model, view_index, at, /*zeros_allowed=*/true);
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  const std::string vat = "bufferViews[" + std::to_string(view_index) + "]";
  size_t stride = view.byteStride ? view.byteStride : natural_stride;
  if (stride < element_bytes) fail(ErrorKind::Input, vat + ": byteStride " + std::to_string(stride) +
                                                         " is smaller than an element of " + at);
  if (count > 0) {
    // Last byte read: offset + (count - 1) * stride + element_bytes, checked without overflow.
    const size_t limit = bytes.size;
    if (offset > limit || (count - 1) > (limit - offset) / stride ||
        element_bytes > limit - offset - (count - 1) * stride)
      fail(ErrorKind::Input, at + ": " + std::to_string(count) + " elements run past the end of " + vat);
  }
  return {bytes.data ? bytes.data + offset : nullptr, stride};  // nullptr: a buffer without data, zeros
}

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index) {
  if (index < 0 || size_t(index) >= model.accessors.size())
    fail(ErrorKind::Input, where(index) + " does not exist (the file has " + std::to_string(model.accessors.size()) +
                               " accessors)");
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const std::string why = unusable_reason(a.extensions);
  if (!why.empty()) fail(ErrorKind::Input, where(index) + ": " + why);
  return a;
}

}  // namespace

std::vector<float> read_float_accessor(const tinygltf::Model& model, int index, int components) {
  const tinygltf::Accessor& a = accessor_at(model, index);
  const std::string at = where(index);
  const int have = type_components(a.type);
  if (have != components)
    fail(ErrorKind::Input, at + ": expected " + std::to_string(components) + " components, the type has " +
                               std::to_string(have));
  const size_t csize = component_size(a.componentType, at);
  const size_t element_bytes = csize * size_t(components);
  // 2^28 elements of up to 16 bytes: past this, sizes would be absurd for a scene and risk overflow.
  if (a.count > (size_t(1) << 28)) fail(ErrorKind::Input, at + ": count " + std::to_string(a.count) + " is too large");
  // Bounds first, so that a count the data cannot hold never allocates.
  ElementView v;
  if (a.bufferView >= 0)
    v = view_elements(model, a.bufferView, a.byteOffset, a.count, element_bytes, element_bytes, at);
  std::vector<float> out(a.count * size_t(components), 0.0f);
  if (v.base) {
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] = decode(v.base + i * v.stride + size_t(c) * csize, a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    if (s.count < 0 || size_t(s.count) > a.count) fail(ErrorKind::Input, at + ": sparse.count exceeds count");
    if (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(ErrorKind::Input, at + ".sparse.indices: componentType must be an unsigned integer type");
    const size_t isize = component_size(s.indices.componentType, at + ".sparse.indices");
    ElementView iv = view_elements(model, s.indices.bufferView, s.indices.byteOffset, size_t(s.count), isize, isize,
                                   at + ".sparse.indices");
    ElementView vv = view_elements(model, s.values.bufferView, s.values.byteOffset, size_t(s.count), element_bytes,
                                   element_bytes, at + ".sparse.values");
    vv.stride = element_bytes;  // sparse values are always tightly packed
    iv.stride = isize;
    for (size_t k = 0; k < size_t(s.count); ++k) {
      uint32_t target = iv.base ? decode_index(iv.base + k * isize, s.indices.componentType) : 0u;
      if (target >= a.count) fail(ErrorKind::Input, at + ".sparse.indices[" + std::to_string(k) + "] = " +
                                                       std::to_string(target) + " is past count");
      for (int c = 0; c < components; ++c)
        out[target * components + c] =
            vv.base ? decode(vv.base + k * element_bytes + size_t(c) * csize, a.componentType, a.normalized) : 0.0f;
    }
  }
  return out;
}

std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = accessor_at(model, index);
  const std::string at = where(index);
  if (a.type != TINYGLTF_TYPE_SCALAR) fail(ErrorKind::Input, at + ": indices must be SCALAR");
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(ErrorKind::Input, at + ": indices must be unsigned integers");
  if (a.count > (size_t(1) << 30)) fail(ErrorKind::Input, at + ": count " + std::to_string(a.count) + " is too large");
  const size_t csize = component_size(a.componentType, at);
  if (a.sparse.isSparse) fail(ErrorKind::Input, at + ": sparse index accessors are not supported");
  ElementView v;
  if (a.bufferView >= 0) v = view_elements(model, a.bufferView, a.byteOffset, a.count, csize, csize, at);
  std::vector<uint32_t> out(a.count, 0u);
  if (v.base) {
    for (size_t i = 0; i < a.count; ++i) out[i] = decode_index(v.base + i * v.stride, a.componentType);
  }
  return out;
}

}  // namespace vkphong
