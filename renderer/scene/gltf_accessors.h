// Reading glTF accessors into plain arrays with every bound checked: strided
// and interleaved views, normalized integers, sparse substitution. Errors name
// the accessor ("accessors[3]: ...").
#pragma once

#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

namespace vkphong {

// Element `components` floats per element (VEC3 -> 3, ...); normalized
// integer types map to [0, 1] or [-1, 1] as glTF specifies.
std::vector<float> read_float_accessor(const tinygltf::Model& model, int index, int components);

// An index accessor (UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT, SCALAR).
std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int index);

}  // namespace vkphong
