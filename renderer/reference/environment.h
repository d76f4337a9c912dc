// The environment light's two terms (docs/lighting.md, "Light from the
// environment"), in double precision:
//   diffuse  = occlusion kd E(N) / pi,      E(N) = integral of L(w) max(N.w, 0) dw
//   specular = ks (1/pi) integral of L(w) max(R.w, 0)^m dw,  R = 2 (N.V) N - V,
// m = n for Phong (R.V) and n/4 for Blinn (its equivalent lobe about R). Each
// texel is a directional light of intensity L Omega / pi, so a constant L
// gives kd L and ks L 2/(m + 1) (the lobe's integral over pi).
// The quadrature functions integrate the texels directly, independently of
// what the device does (order-2 spherical harmonics for E, a prefiltered lobe
// map for the specular); sh9_* is the CPU twin of the device's SH projection,
// kept to measure that approximation.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "image/environment_map.h"

namespace vkphong::reference {

// E(N)/pi by summing every texel (centre direction, exact solid angle).
glm::dvec3 environment_irradiance(const EnvironmentMap& map, const glm::dvec3& N);
// (1/pi) integral of L max(R.w, 0)^m dw, the same way.
glm::dvec3 environment_lobe(const EnvironmentMap& map, const glm::dvec3& R, double m);

// The Phong-equivalent exponent of a material's lobe: n (Phong) or n/4 (Blinn).
double environment_lobe_exponent(bool blinn, double n);
// 2/(m + 1): the lobe's integral over the sphere divided by pi.
double environment_lobe_weight(double m);

// Both terms at a surface point (unit N, V).
struct EnvironmentTerms {
  glm::dvec3 diffuse{0.0}, specular{0.0};
};
EnvironmentTerms environment_terms(const EnvironmentMap& map, const glm::dvec3& N, const glm::dvec3& V,
                                   const glm::dvec3& kd, const glm::dvec3& ks, double n, bool blinn,
                                   double occlusion);

// The nine real SH coefficients (l <= 2) of L, per colour channel, and the
// irradiance/pi they give (Ramamoorthi & Hanrahan 2001's A_l = pi, 2pi/3, pi/4).
using Sh9 = std::array<glm::dvec3, 9>;
Sh9 sh9_project(const EnvironmentMap& map);
glm::dvec3 sh9_irradiance(const Sh9& sh, const glm::dvec3& N);

}  // namespace vkphong::reference
