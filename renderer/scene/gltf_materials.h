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

// Every glTF texture with its image decoded to RGBA8 and its sampler; a
// missing or undecodable image is an error naming images[i].
std::vector<Texture> convert_textures(tinygltf::Model& model);

// Marks each texture sRGB (colour maps) or linear (metallic-roughness,
// occlusion, normal maps), adding a linear copy of one read both ways.
void assign_texture_encodings(std::vector<Texture>& textures, std::vector<Material>& materials);

Material convert_material(const tinygltf::Model& model, int index, std::vector<std::string>& warnings);

// A distributed light (extras.shape): a rectangle in the node's local XY plane
// or a tube along local X, drawn as the sum of a grid of point samples.
struct LightShape {
  enum class Type : uint8_t { Point, Rect, Tube } type = Type::Point;
  glm::dvec2 size{0.0};      // rect: [w, h]; tube: [length, 0]
  glm::ivec2 samples{1, 1};  // rect: [u, v]; tube: [k, 1]
};

struct FileLight {
  Light light;      // in its node's local frame: at the origin, pointing along -Z
  LightShape shape;
};

FileLight convert_light(const tinygltf::Light& light, int index);

// The light in world space: its samples (one for a plain light), each carrying
// Il / count, placed by the node's world transform.
std::vector<Light> place_light(const FileLight& light, const glm::dmat4& world, const std::string& where);

// The scene's extras.ambient, or 0.
glm::dvec3 scene_ambient(const tinygltf::Value& extras, const std::string& where);

}  // namespace vkphong
