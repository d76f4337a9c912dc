// The GLB container (glTF 2.0 binary): a 12-byte header, a JSON chunk and an
// optional BIN chunk. Every length is checked against the bytes there are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace vkphong {

bool has_glb_magic(const unsigned char* bytes, size_t size);

struct GlbChunks {
  const char* json = nullptr;
  size_t json_size = 0;
  const unsigned char* bin = nullptr;  // nullptr: no BIN chunk
  size_t bin_size = 0;
};

// The chunks of a GLB held in `bytes` (which has the magic), or an Error naming `path`.
GlbChunks split_glb(const unsigned char* bytes, size_t size, const std::string& path);

}  // namespace vkphong
