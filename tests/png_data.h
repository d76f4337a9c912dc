// Tiny images for tests that write their own textures: an RGBA8 PNG as a
// data: URI payload, and the sRGB decode the GPU applies to colour maps.
#pragma once

#include "gltf_bytes.h"  // base64

#include <string>
#include <vector>

namespace vkphong::test {

// A minimal RGBA8 PNG (zlib from the system), rows top to bottom.
std::vector<unsigned char> png_rgba(int w, int h, const std::vector<unsigned char>& rgba);
// "data:image/png;base64,..." of png_rgba.
std::string png_data_uri(int w, int h, const std::vector<unsigned char>& rgba);
// The exact sRGB curve for an 8-bit value.
double srgb_to_linear(int c);

}  // namespace vkphong::test
