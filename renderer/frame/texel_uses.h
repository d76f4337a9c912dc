// Which channels of each scene texture a draw can read, so a texture is
// stored in the narrowest format that samples the same for those channels
// (frame/gpu_textures.h): the shaders read occlusion's R (texturing.glsl) and
// a metallic-roughness map's G and B (maps.glsl, map_texels); every other
// map (base colour and its alpha, emissive, normal, specular-glossiness) all
// four. Only linear data narrows: lavapipe, like most devices, has no R8 or
// R8G8 sRGB format, and an sRGB map is never an occlusion or
// metallic-roughness one (scene/gltf_materials.cpp gives such a texture a
// linear copy).
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace vkphong {

enum class TexelUse : uint8_t {
  None,       // no material reads it: not uploaded (its descriptor is the white texture's)
  Red,        // R only: R8_UNORM
  GreenBlue,  // G and B only: R8G8_UNORM holding G, B, viewed as (0, R, G, 1)
  All,        // RGBA8
};

// Per scene texture, what the scene's materials read of it.
std::vector<TexelUse> texel_uses(const Scene& scene);

}  // namespace vkphong
