// glTF materials to the Phong model's parameters (docs/scene-format.md):
// KHR_materials_common, the derived mapping of pbrMetallicRoughness and
// spec-gloss (pbr_mapping.h), KHR_materials_unlit, and vkphong's `extras`.
// The lights: gltf_lights.h.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/pbr_mapping.h"
#include "scene/scene.h"

namespace vkphong {

// Every glTF texture with its image decoded to RGBA8 and its sampler; a
// missing or undecodable image is an error naming images[i]. A texture whose
// image is in `encoded` (by image index: kept encoded, gltf_images.h) holds
// its bytes (Texture::encoded) and no texels.
std::vector<Texture> convert_textures(tinygltf::Model& model,
                                      const std::vector<std::shared_ptr<const EncodedTexels>>& encoded = {});

// Marks each texture sRGB (colour maps) or linear (metallic-roughness,
// occlusion, normal maps), adding a linear copy of one read both ways.
void assign_texture_encodings(std::vector<Texture>& textures, std::vector<Material>& materials);

Material convert_material(const tinygltf::Model& model, int index, std::vector<std::string>& warnings);

}  // namespace vkphong
