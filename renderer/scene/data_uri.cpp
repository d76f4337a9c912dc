#include "scene/data_uri.h"

#include <cctype>

#include "scene/gltf_file_access.h"

namespace vkphong {
namespace {

int base64_value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;  // '-' and '_': the URL-safe alphabet
  if (c == '/' || c == '_') return 63;
  return -1;
}

struct Parts {
  std::string media_type;
  bool base64 = false;
  size_t payload = 0;  // offset of the payload in the URI
};

bool split(const std::string& uri, Parts& p) {
  if (!is_data_uri(uri)) return false;
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) return false;
  std::string header = uri.substr(5, comma - 5);
  const std::string b64 = ";base64";
  if (header.size() >= b64.size() && header.compare(header.size() - b64.size(), b64.size(), b64) == 0) {
    p.base64 = true;
    header.resize(header.size() - b64.size());
  }
  p.media_type = header.substr(0, header.find(';'));
  p.payload = comma + 1;
  return true;
}

}  // namespace

bool is_data_uri(const std::string& uri) { return uri.compare(0, 5, "data:") == 0; }

std::optional<DataUri> decode_data_uri(const std::string& uri, std::string& why) {
  Parts p;
  if (!split(uri, p)) {
    why = "a data: URI needs a ',' before its payload";
    return std::nullopt;
  }
  DataUri out;
  out.media_type = p.media_type;
  if (!p.base64) {
    const std::string bytes = url_decoded(uri.substr(p.payload));
    out.bytes.assign(bytes.begin(), bytes.end());
    return out;
  }
  size_t end = uri.size();
  size_t pad = 0;
  while (end > p.payload && uri[end - 1] == '=' && pad < 2) --end, ++pad;
  const size_t n = end - p.payload;
  if ((n + pad) % 4 != 0 && pad != 0) {
    why = "the data: URI is not valid base64 (bad padding)";
    return std::nullopt;
  }
  if (n % 4 == 1) {
    why = "the data: URI is not valid base64 (its length)";
    return std::nullopt;
  }
  out.bytes.reserve(n / 4 * 3 + 2);
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = p.payload; i < end; ++i) {
    const int v = base64_value(static_cast<unsigned char>(uri[i]));
    if (v < 0) {
      why = "the data: URI is not valid base64 (character " + std::to_string(i - p.payload) + " of the payload)";
      return std::nullopt;
    }
    acc = (acc << 6) | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.bytes.push_back(static_cast<unsigned char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

}  // namespace vkphong
