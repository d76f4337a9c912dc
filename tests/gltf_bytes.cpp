#include "gltf_bytes.h"

#include <cstdint>
#include <cstring>

namespace vkphong::test {

std::string base64(const Bytes& b) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < b.size(); i += 3) {
    const uint32_t v = uint32_t(b[i]) << 16 | (i + 1 < b.size() ? uint32_t(b[i + 1]) << 8 : 0) |
                       (i + 2 < b.size() ? uint32_t(b[i + 2]) : 0);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < b.size() ? t[(v >> 6) & 63] : '=';
    out += i + 2 < b.size() ? t[v & 63] : '=';
  }
  return out;
}

Bytes glb_bytes(const nlohmann::json& doc, const Bytes& bin) {
  std::string j = doc.dump();
  while (j.size() % 4) j += ' ';
  Bytes out = {'g', 'l', 'T', 'F', 2, 0, 0, 0, 0, 0, 0, 0};  // magic, version 2, length (below)
  auto u32 = [&](uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(uint8_t(v >> (8 * k)));
  };
  u32(uint32_t(j.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), j.begin(), j.end());
  u32(uint32_t(bin.size()));
  out.insert(out.end(), {'B', 'I', 'N', 0});
  out.insert(out.end(), bin.begin(), bin.end());
  const uint32_t total = uint32_t(out.size());
  for (int k = 0; k < 4; ++k) out[8 + k] = uint8_t(total >> (8 * k));
  return out;
}

Bytes triangle_bytes() {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t idx[4] = {0, 1, 2, 0};
  const float uv[6] = {0, 0, 1, 0, 0, 1};
  Bytes b(68);
  std::memcpy(b.data(), pos, 36);
  std::memcpy(b.data() + 36, idx, 8);
  std::memcpy(b.data() + 44, uv, 24);
  return b;
}

}  // namespace vkphong::test
