// The bytes of glTF test files: base64 for data: URIs and the GLB container.
// Shared by the unit and device tests and by tests/fuzz/make_seeds (nlohmann only).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkphong::test {

using Bytes = std::vector<unsigned char>;

std::string base64(const Bytes& b);

// A GLB file: header, the JSON chunk (`doc`, padded with spaces to 4 bytes),
// then a BIN chunk holding `bin` exactly as given (callers pad it, or test its padding).
Bytes glb_bytes(const nlohmann::json& doc, const Bytes& bin);

// A triangle (0,0,0) (1,0,0) (0,1,0) with texcoords, 68 bytes: POSITION at 0..35,
// uint16 indices at 36..41 (+2 padding), TEXCOORD_0 at 44..67.
Bytes triangle_bytes();

}  // namespace vkphong::test
