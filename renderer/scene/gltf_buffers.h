// Every buffer's bytes, loaded by vkphong rather than tinygltf: a data: URI
// (base64 or percent-encoded), an external file inside the scene's folder (its
// size judged before reading, only byteLength bytes read), or a GLB's BIN
// chunk (at least byteLength bytes; the chunk's padding is allowed). A buffer
// with no data (no uri in a .gltf, as meshopt's fallback buffers are) reads as
// zeros for accessors, like an accessor without a bufferView, with one warning
// (none for a meshopt fallback); an image or compressed data in it is an error.
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_document.h"
#include "scene/gltf_file_access.h"

namespace vkphong {

struct BufferSources {
  const SceneFolder* folder = nullptr;
  const unsigned char* bin = nullptr;  // the GLB's BIN chunk, if any
  size_t bin_size = 0;
  bool glb = false;
  uint64_t max_file_bytes = 0;
};

void load_buffers(tinygltf::Model& model, const std::vector<DocumentSide::BufferSource>& sources,
                  const BufferSources& from, std::vector<std::string>& warnings);

// The bytes of bufferViews[index], bounds checked against the loaded buffer;
// an Error naming `user` ("images[2]") otherwise. In a buffer without data:
// {nullptr, byteLength} (zeros) when `zeros_allowed`, else an Error.
struct ByteSpan {
  const unsigned char* data = nullptr;
  size_t size = 0;
};
ByteSpan buffer_view_bytes(const tinygltf::Model& model, int index, const std::string& user, bool zeros_allowed = false);

}  // namespace vkphong
