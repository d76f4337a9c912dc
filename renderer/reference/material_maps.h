// The CPU reference of the material maps (docs/scene-format.md, "Material
// maps"): how the texels at a surface point turn a material's factors into
// the Phong parameters, and how a normal map tilts the normal. Written from
// the documented conventions, independently of shaders/texturing.glsl, in
// double precision; the texels are given as the linear values the GPU reads
// (sRGB maps already decoded, 8-bit data maps as n/255).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong::reference {

// One texel per map. A map the material does not have is not read.
struct MapTexels {
  glm::dvec4 base{1.0};      // base colour / diffuse: linear rgb, alpha
  glm::dvec4 params{1.0};    // metallic-roughness: g roughness, b metallic; spec-gloss: rgb specular, a glossiness
  glm::dvec3 emissive{1.0};  // linear rgb
  double occlusion = 1.0;    // the red channel
  glm::dvec3 normal{0.5, 0.5, 1.0};  // the texel in [0, 1]; 2t - 1 is the tangent-space normal
};

// The material at a point with its maps applied:
//  - metallic-roughness: c = baseColorFactor x base, metallic = metallicFactor x params.b,
//    roughness = roughnessFactor x params.g, then the derived mapping
//    (scene/pbr_mapping.h, docs/scene-format.md);
//  - specular-glossiness: diffuse = diffuseFactor x base, F0 = specularFactor x params.rgb,
//    glossiness = glossinessFactor x params.a, then the same derived mapping;
//  - otherwise (KHR_materials_common, unlit): ambient and kd times the base texel;
//  - then emission x emissive, ambient x (1 + strength (occlusion - 1)).
Material apply_maps(const Material& material, const MapTexels& texels);

// The normal-mapped normal: t = 2 texel - 1, (t.x, t.y) x scale, in the frame
// T = normalize(tangent - N (N.tangent)), B = cross(N, T) sign(w), N; normalised.
// N is unit; a tangent parallel to N (or zero) leaves N unchanged.
glm::dvec3 apply_normal_map(const glm::dvec3& N, const glm::dvec4& tangent, const glm::dvec3& texel, double scale);

}  // namespace vkphong::reference
