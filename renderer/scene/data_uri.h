// data: URIs (RFC 2397) as glTF embeds buffers and images: "data:[type][;base64],payload".
// A base64 payload must be base64 throughout (tinygltf kept a valid prefix);
// a payload without ";base64" is percent-encoded bytes.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vkphong {

bool is_data_uri(const std::string& uri);

struct DataUri {
  std::string media_type;  // "image/png", "" when not given
  std::vector<unsigned char> bytes;
};

// The decoded payload, or nullopt with `why` set when the URI is malformed.
std::optional<DataUri> decode_data_uri(const std::string& uri, std::string& why);

}  // namespace vkphong
