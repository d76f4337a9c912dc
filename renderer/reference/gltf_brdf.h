// The glTF 2.0 metallic-roughness BRDF (the specification's Appendix B), in
// double precision, and its integrals: what the derived Phong mapping
// (scene/pbr_mapping.h, docs/scene-format.md) is fitted to and tested against.
// Independent of the mapping: nothing here reads a Material.
#pragma once

#include <functional>

#include <glm/glm.hpp>

namespace vkphong::reference {

struct PbrSurface {
  glm::dvec3 base{1.0};
  double metallic = 1.0, roughness = 1.0;
};

// f(L, V) per channel for unit L, V in the frame where N = +Z: mix(dielectric,
// metal, metallic) with dielectric = fresnel_mix(0.04; Lambert base/pi; GGX
// specular), metal = Schlick(F0 = base) x GGX specular, alpha = roughness^2,
// D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2), V the height-correlated
// Smith visibility. Zero unless N.L > 0 and N.V > 0.
glm::dvec3 gltf_brdf(const PbrSurface& s, const glm::dvec3& L, const glm::dvec3& V);

// Reflected radiance towards V from a directional light of irradiance E
// (perpendicular to it) from L: f E (N.L). With vkphong's Il = E / pi
// (docs/scene-format.md) this is pi f Il (N.L).
glm::dvec3 gltf_radiance(const PbrSurface& s, const glm::dvec3& L, const glm::dvec3& V, double Il);

// The integral over the hemisphere N.L > 0 of h(L) (N.L) dw, by the midpoint
// rule in (theta, phi): `rings` x 4 `rings` cells, each weighted by its
// cos(theta) sin(theta) dtheta dphi. A lobe narrower than a cell needs more rings.
glm::dvec3 cosine_weighted_integral(const std::function<glm::dvec3(const glm::dvec3& L)>& h, int rings);

// The directional albedo seen from V: integral of f (N.L) dw, what the
// surface reflects of uniform unit radiance (the model's ambient, per Ia).
glm::dvec3 gltf_directional_albedo(const PbrSurface& s, const glm::dvec3& V, int rings = 400);

}  // namespace vkphong::reference
