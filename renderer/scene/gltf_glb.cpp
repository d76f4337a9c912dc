#include "scene/gltf_glb.h"

#include <algorithm>

#include "util/error.h"

namespace vkphong {
namespace {

constexpr uint32_t kJson = 0x4E4F534A, kBin = 0x004E4942;

}  // namespace

bool has_glb_magic(const unsigned char* bytes, size_t size) {
  return size >= 4 && std::equal(bytes, bytes + 4, "glTF");
}

GlbChunks split_glb(const unsigned char* bytes, size_t size, const std::string& path) {
  const uint32_t version = size < 8 ? 0 : le32(bytes + 4);
  if (version != 2)
    fail(ErrorKind::Input, path + ": GLB container version " + std::to_string(version) + " (vkphong reads version 2)");
  if (size < 20)
    fail(ErrorKind::Input, path + ": GLB header is truncated (" + std::to_string(size) +
                               " bytes; the header and first chunk header need 20)");
  const uint32_t length = le32(bytes + 8);
  if (length > size)
    fail(ErrorKind::Input, path + ": GLB header length " + std::to_string(length) + " is past the end of the file (" +
                               std::to_string(size) + " bytes)");
  GlbChunks out;
  size_t at = 12;
  for (int chunk = 0; at + 8 <= length; ++chunk) {
    const uint32_t chunk_length = le32(bytes + at), type = le32(bytes + at + 4);
    if (uint64_t(at) + 8 + chunk_length > length)
      fail(ErrorKind::Input, path + ": GLB chunk " + std::to_string(chunk) + " length " + std::to_string(chunk_length) +
                                 " runs past the container length " + std::to_string(length));
    const unsigned char* data = bytes + at + 8;
    if (chunk == 0) {
      if (type != kJson) fail(ErrorKind::Input, path + ": GLB chunk 0 is not JSON");
      out.json = reinterpret_cast<const char*>(data);
      out.json_size = chunk_length;
    } else if (chunk == 1 && type == kBin) {
      out.bin = data;
      out.bin_size = chunk_length;
    } else if (type == kJson || type == kBin) {
      fail(ErrorKind::Input, path + ": GLB chunk " + std::to_string(chunk) + " repeats a JSON or BIN chunk");
    }  // any other chunk type: ignored, as the specification says
    at += 8 + size_t(chunk_length);
    at = (at + 3) & ~size_t(3);
  }
  if (!out.json) fail(ErrorKind::Input, path + ": GLB has no JSON chunk");
  return out;
}

}  // namespace vkphong
