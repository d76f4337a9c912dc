#include "scene/gltf_compression.h"

#include <string>

#include "scene/gltf_buffers.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

#ifdef VKPHONG_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

namespace vkphong {
namespace {

const tinygltf::Value* meshopt_extension(const tinygltf::BufferView& v, std::string& name) {
  for (const char* ext : {"EXT_meshopt_compression", "KHR_meshopt_compression"}) {
    auto it = v.extensions.find(ext);
    if (it != v.extensions.end()) {
      name = ext;
      return &it->second;
    }
  }
  return nullptr;
}

uint64_t member(const tinygltf::Value& e, const char* key, const std::string& at, bool required, uint64_t fallback = 0) {
  if (!e.Has(key)) {
    if (required) fail(ErrorKind::Input, at + "." + key + ": missing");
    return fallback;
  }
  const tinygltf::Value& v = e.Get(key);
  if (!v.IsNumber() || v.GetNumberAsDouble() < 0 || v.GetNumberAsDouble() > 9e15 ||
      v.GetNumberAsDouble() != double(uint64_t(v.GetNumberAsDouble())))
    fail(ErrorKind::Input, at + "." + key + ": expected a non-negative integer");
  return uint64_t(v.GetNumberAsDouble());
}

std::string text(const tinygltf::Value& e, const char* key, const char* fallback) {
  return e.Has(key) && e.Get(key).IsString() ? e.Get(key).Get<std::string>() : fallback;
}

#ifdef VKPHONG_HAVE_MESHOPTIMIZER
// The view's filter, undone in place on the decoded bytes.
void apply_meshopt_filter(const std::string& filter, std::vector<unsigned char>& out, uint64_t count, uint64_t stride,
                          const std::string& at) {
  if (filter == "OCTAHEDRAL") {
    if (stride != 4 && stride != 8) fail(ErrorKind::Input, at + ": the OCTAHEDRAL filter needs byteStride 4 or 8");
    meshopt_decodeFilterOct(out.data(), size_t(count), size_t(stride));
  } else if (filter == "QUATERNION") {
    if (stride != 8) fail(ErrorKind::Input, at + ": the QUATERNION filter needs byteStride 8");
    meshopt_decodeFilterQuat(out.data(), size_t(count), size_t(stride));
  } else if (filter == "EXPONENTIAL") {
    if (stride % 4) fail(ErrorKind::Input, at + ": the EXPONENTIAL filter needs a byteStride that is a multiple of 4");
    meshopt_decodeFilterExp(out.data(), size_t(count), size_t(stride));
  } else if (filter != "NONE") {
    fail(ErrorKind::Input, at + ".filter: " + quoted(filter) + " is not one this build's meshoptimizer decodes");
  }
}
#endif

}  // namespace

bool have_meshopt() {
#ifdef VKPHONG_HAVE_MESHOPTIMIZER
  return true;
#else
  return false;
#endif
}

void decode_meshopt_views(tinygltf::Model& model) {
  const size_t views = model.bufferViews.size();
  for (size_t i = 0; i < views; ++i) {
    std::string ext_name;
    const tinygltf::Value* ext = meshopt_extension(model.bufferViews[i], ext_name);
    if (!ext) continue;
    const std::string at = "bufferViews[" + std::to_string(i) + "].extensions." + ext_name;
    if (!ext->IsObject()) fail(ErrorKind::Input, at + ": expected an object");
#ifndef VKPHONG_HAVE_MESHOPTIMIZER
    fail(ErrorKind::Input, at + ": this build of vkphong has no meshoptimizer decoder");
#else
    const uint64_t buffer = member(*ext, "buffer", at, true), offset = member(*ext, "byteOffset", at, false);
    const uint64_t length = member(*ext, "byteLength", at, true), stride = member(*ext, "byteStride", at, true);
    const uint64_t count = member(*ext, "count", at, true);
    const std::string mode = text(*ext, "mode", ""), filter = text(*ext, "filter", "NONE");
    // The compressed bytes, as a view of their own (bounds checked like any view).
    if (buffer >= model.buffers.size()) fail(ErrorKind::Input, at + ".buffer: buffers[" + std::to_string(buffer) + "] does not exist");
    tinygltf::BufferView source;
    source.buffer = int(buffer);
    source.byteOffset = size_t(offset);
    source.byteLength = size_t(length);
    model.bufferViews.push_back(source);
    const ByteSpan src = buffer_view_bytes(model, int(model.bufferViews.size() - 1), at);
    model.bufferViews.pop_back();

    tinygltf::BufferView& view = model.bufferViews[i];
    if (count > (uint64_t(1) << 28) || stride == 0 || stride > 256 || count * stride > view.byteLength)
      fail(ErrorKind::Input, at + ": count " + std::to_string(count) + " x byteStride " + std::to_string(stride) +
                                 " does not fit the bufferView's byteLength " + std::to_string(view.byteLength));
    std::vector<unsigned char> out(view.byteLength, 0);
    int rc = -1;
    if (mode == "ATTRIBUTES") {
      if (stride % 4) fail(ErrorKind::Input, at + ".byteStride: must be a multiple of 4 for ATTRIBUTES");
      rc = meshopt_decodeVertexBuffer(out.data(), size_t(count), size_t(stride), src.data, src.size);
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
      if (stride != 2 && stride != 4) fail(ErrorKind::Input, at + ".byteStride: must be 2 or 4 for " + mode);
      if (mode == "TRIANGLES" && count % 3) fail(ErrorKind::Input, at + ".count: must be a multiple of 3 for TRIANGLES");
      rc = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out.data(), size_t(count), size_t(stride), src.data, src.size)
                               : meshopt_decodeIndexSequence(out.data(), size_t(count), size_t(stride), src.data, src.size);
    } else {
      fail(ErrorKind::Input, at + ".mode: unknown value " + quoted(mode) + " (ATTRIBUTES, TRIANGLES, INDICES)");
    }
    if (rc != 0)
      fail(ErrorKind::Input, at + ": the compressed data cannot be decoded (corrupt, or an encoding newer than "
                                  "this build's meshoptimizer " + std::to_string(MESHOPTIMIZER_VERSION / 100) + "." +
                                  std::to_string(MESHOPTIMIZER_VERSION % 100) + " reads)");
    apply_meshopt_filter(filter, out, count, stride, at);
    tinygltf::Buffer decoded;
    decoded.name = "vkphong: decoded " + at;
    decoded.data = std::move(out);
    model.buffers.push_back(std::move(decoded));
    view.buffer = int(model.buffers.size() - 1);
    view.byteOffset = 0;
    if (mode == "ATTRIBUTES" && view.byteStride == 0) view.byteStride = size_t(stride);
#endif
  }
}

}  // namespace vkphong
