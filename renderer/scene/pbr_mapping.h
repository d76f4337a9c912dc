// The glTF pbr materials to the Phong model's parameters: the lobe fit of
// docs/scene-format.md ("Derived mapping of the pbr materials"). One copy for
// the factors (scene/gltf_materials.cpp) and the CPU reference's per-texel
// path; shaders/maps.glsl is its GLSL twin, checked against it by tests.
#pragma once

#include <glm/glm.hpp>

namespace vkphong {

// The Blinn exponent of a roughness: n = 2/alpha^2 - 2 (alpha = roughness^2),
// the exponent whose normalised Blinn lobe (n + 2)/(2 pi) (N.H)^n has GGX's
// peak 1/(pi alpha^2); clamped to [kMinPbrShininess, kMaxPbrShininess]
// (roughness 0: the upper end). Roughness is clamped to [0, 1] first.
inline constexpr double kMinPbrShininess = 0.0;
inline constexpr double kMaxPbrShininess = 1e6;
double shininess_from_roughness(double roughness);

// E(r): the glTF specular lobe's directional albedo seen head on with F = 1
// (GGX D, height-correlated Smith visibility), a polynomial fit to the fp64
// integral (error <= 0.0012 over [0, 1]; tests/pbr_mapping_test.cpp).
double pbr_lobe_albedo(double roughness);

// ks / F0: (n + 2)/8 x E(r) / A(n), A(n) = 1 - 2^-(n + 2)/2 the normalised
// Blinn lobe's own head-on albedo, so the model's lobe reflects E(r) F0.
double pbr_lobe_scale(double roughness);

// The model's parameters of a pbr material at one point; specular_tinted and
// ambient_per_specular as scene.h's Material has them (how COLOR_0 tints).
struct PhongFromPbr {
  glm::dvec3 ambient{0.0}, diffuse{0.0}, specular{0.0};
  glm::dvec3 specular_tinted{0.0};
  double ambient_per_specular = 0.0;  // E(r) / pbr_lobe_scale(r)
  double shininess = 0.0;
};

// F0 = mix(0.04, c, metallic), kd = 0.96 (1 - metallic) c, ks = F0 x scale,
// ka = kd + F0 E(r); the colour tints c's share (kd, metallic c's ks and ka).
PhongFromPbr phong_from_metallic_roughness(const glm::dvec3& base, double metallic, double roughness);

// F0 = specular, kd = diffuse (1 - max(F0)), roughness 1 - glossiness, the
// rest as above; the colour tints kd only (the extension's COLOR_0 is diffuse's).
PhongFromPbr phong_from_specular_glossiness(const glm::dvec3& diffuse, const glm::dvec3& specular, double glossiness);

// Writes the mapped parameters onto the material (ambient, diffuse, specular and their
// tints, shininess); the loader's factors and the reference's per-texel path share it.
struct Material;
void set_phong_parameters(const PhongFromPbr& p, Material& m);

}  // namespace vkphong
