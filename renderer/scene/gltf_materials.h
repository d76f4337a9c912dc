// glTF materials and lights to the Phong model's parameters
// (docs/scene-format.md): KHR_materials_common, the documented mapping of
// pbrMetallicRoughness, KHR_lights_punctual, and vkphong's `extras`.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/scene.h"

namespace vkphong {

// Blinn exponent from glTF roughness: n = 2/alpha^2 - 2 with alpha = roughness^2,
// clamped to [kMinPbrShininess, kMaxPbrShininess].
inline constexpr double kMinPbrShininess = 1.0;
inline constexpr double kMaxPbrShininess = 1e6;
double shininess_from_roughness(double roughness);

Material convert_material(const tinygltf::Model& model, int index, std::vector<std::string>& warnings);

// The light as defined in the file, in its node's local frame (position at the
// origin, pointing along -Z); the loader places it with the node's transform.
Light convert_light(const tinygltf::Light& light, int index);

// The scene's extras.ambient, or 0.
glm::dvec3 scene_ambient(const tinygltf::Value& extras, const std::string& where);

}  // namespace vkphong
