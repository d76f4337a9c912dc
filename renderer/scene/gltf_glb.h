// The GLB container (glTF 2.0 binary): a 12-byte header, a JSON chunk and an
// optional BIN chunk. Every length is checked against the bytes there are.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace vkphong {

bool has_glb_magic(const unsigned char* bytes, size_t size);

// A little-endian 32-bit field of the header or a chunk header.
inline uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

struct GlbChunks {
  const char* json = nullptr;
  size_t json_size = 0;
  const unsigned char* bin = nullptr;  // nullptr: no BIN chunk
  size_t bin_size = 0;
};

// The chunks of a GLB held in `bytes` (which has the magic), or an Error naming `path`.
GlbChunks split_glb(const unsigned char* bytes, size_t size, const std::string& path);

}  // namespace vkphong
