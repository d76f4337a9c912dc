// Compressed and encoded inputs written by the tests themselves (never copied
// from a third party): PNG, JPEG and WebP images from pixels, Draco and
// meshopt geometry from vertices, with the real encoders of the libraries
// vkphong decodes with. Used by loader_decoders_test.cpp and by the fuzzer's
// seed writer (tests/fuzz/make_seeds.cpp).
#pragma once

#include "gltf_bytes.h"  // Bytes, base64

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkphong::test {


// `rgba` is width * height * 4 bytes. PNG: colour type 6 (RGBA), or with
// `grey` set colour type 0 from the red channel; `bits` 8 or 16 (16: each
// sample v written as v * 257).
Bytes encode_png(int width, int height, const std::vector<uint8_t>& rgba, int bits = 8, bool grey = false);
Bytes encode_jpeg(int width, int height, const std::vector<uint8_t>& rgba, int quality = 95);
Bytes encode_webp_lossless(int width, int height, const std::vector<uint8_t>& rgba);

// Draco: a mesh of `positions` and triangles `indices`, positions unquantized.
// The POSITION attribute's unique id is 0.
Bytes encode_draco(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

// meshopt: vertices of `stride` bytes, and a triangle index buffer (4-byte indices).
Bytes encode_meshopt_vertices(const void* vertices, size_t count, size_t stride);
Bytes encode_meshopt_triangles(const std::vector<uint32_t>& indices, size_t vertex_count);


}  // namespace vkphong::test
