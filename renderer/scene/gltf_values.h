// Reading glTF JSON values (tinygltf::Value) that must be finite numbers,
// failing with an error that names where in the file: the materials' and
// the lights' extensions and extras share these.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace vkphong {

// A number array of exactly `n` finite entries, or fails naming `where`.
std::vector<double> json_numbers(const tinygltf::Value& v, size_t n, const std::string& where);
// A finite number, or fails naming `where`.
double json_number(const tinygltf::Value& v, const std::string& where);
// The first three entries as a colour.
inline glm::dvec3 json_rgb(const std::vector<double>& c) { return {c[0], c[1], c[2]}; }

}  // namespace vkphong
