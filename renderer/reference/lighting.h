// The CPU reference of vkphong's lighting model (docs/lighting.md,
// docs/scene-format.md), in double precision. It is written independently of the
// GLSL shaders from the same conventions; tests compare GPU images against it,
// so every convention below is stated exactly, and speed does not matter.
//
// Preconditions (what "valid input" means here): normals and light directions
// are unit length, a point eye is not on the surface point (V = normalize(E - P)
// needs E != P), and every number is finite. Under them no function returns a
// non-finite value. The final result is not clamped: HDR values pass through.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong::reference {

// Below this length a vector is treated as zero: the light sits on the surface
// (|Lpos - P|), or Blinn's half vector vanishes (|L + V|, i.e. L = -V).
inline constexpr double kZeroLength = 1e-12;
// The smallest attenuation denominator: keeps f(d) = 1/denominator finite as
// d -> 0 (at most 1e12), and for custom coefficients that sum to <= 0.
inline constexpr double kMinAttenuationDenominator = 1e-12;
// The highlight fades in over 0 < N.L < this (smoothstep), so it does not pop
// on at the terminator: the lecture's model switches it off at N.L = 0 while
// R.V (or N.H) is still positive there. The band is where the diffuse term is
// under 1% of its peak; above it the model is exactly the lecture's.
inline constexpr double kTerminatorWidth = 0.01;

// KHR_lights_punctual's guard against inner == outer cone angles.
inline constexpr double kMinSpotCosineSpan = 0.001;

struct SurfacePoint {
  glm::dvec3 position{0.0};  // world space
  glm::dvec3 normal{0, 0, 1};  // unit length, the side being shaded
  glm::dvec4 color{1.0};     // COLOR_0 (rgb multiply ambient and diffuse; alpha ignored here)
};

// Each term separately, linear RGB; they sum to the beauty value.
struct LightingTerms {
  glm::dvec3 emission{0.0}, ambient{0.0}, diffuse{0.0}, specular{0.0}, transmitted{0.0};
  glm::dvec3 total() const;  // emission + ambient + diffuse + specular + transmitted
};

// One light as seen from a surface point.
struct LightSample {
  glm::dvec3 L{0.0};       // unit, from the surface towards the light
  double distance = 0.0;   // |Lpos - P|; +infinity for directional lights
  double attenuation = 1;  // f(distance), see attenuation()
  double spot = 1;         // see spot_factor()
};

// L, distance, attenuation and spot factor of `light` at `position`.
// Point/spot: L = normalize(Lpos - P); when |Lpos - P| <= kZeroLength the light
// is on the surface and L = normal (the distance stays that small length, so
// attenuation clamps). Directional: L = -light.direction, distance = +infinity.
LightSample sample_light(const Light& light, const glm::dvec3& position, const glm::dvec3& normal);

// f(d). Directional: 1. Custom: 1 / max(a0 + a1 d + a2 d^2, 1e-12). Otherwise
// 1 / max(d^2, 1e-12), times clamp(1 - (d/range)^4, 0, 1)^2 when range > 0.
double attenuation(const Light& light, double distance);

// The spot cone at unit L (surface towards light). 1 for point/directional.
// With cd = dot(light.direction, -L): KHR smooth falloff (no spot_exponent)
// t = clamp((cd - cos_outer) / max(0.001, cos_inner - cos_outer), 0, 1), t^2;
// Warn (spot_exponent = s): cd >= cos_outer ? specular_power(cd, s) : 0.
double spot_factor(const Light& light, const glm::dvec3& L);

// c > 0 ? pow(c, n) : 0, for every n >= 0 including 0.
double specular_power(double cosine, double n);

// The bare highlight lobes, without the N.L > 0 gate (shade() applies it).
// Phong: R = 2N(N.L) - L, specular_power(R.V, n).
double phong_specular(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V, double n);
// Blinn: h = L + V; 0 when |h| <= kZeroLength (L = -V), else specular_power(N.h/|h|, n).
double blinn_specular(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V, double n);

// smoothstep(0, kTerminatorWidth, N.L): multiplies each light's highlight.
double terminator_fade(double n_dot_l);

// Schlick's angle-dependent weight W = ks + (1 - ks)(1 - N.L)^5, per channel.
glm::dvec3 schlick_weight(const glm::dvec3& ks, double n_dot_l);

// H' for the transmitted term, eta = eta2/eta1: normalize(-L - eta V), which
// is the lecture's (-L - eta V)/(eta - 1) normalised for eta > 1, continuous
// through eta = 1; L where -L - eta V vanishes (eta = 1, V = -L).
glm::dvec3 transmitted_half_vector(const glm::dvec3& L, const glm::dvec3& V, double eta);

// The specular model a material is shaded with: None stays None (LAMBERT and
// CONSTANT materials), otherwise the override (the command line's --specular)
// when given, else the material's own model.
SpecularModel effective_specular_model(const Material& material, std::optional<SpecularModel> specular_override);

// The whole model at one surface point, seen from `eye`:
//   emission = material.emission
//   ambient  = scene_ambient * material.ambient * color.rgb
//   per light, w = attenuation * spot * intensity:
//     diffuse  += w * material.diffuse * color.rgb * max(N.L, 0)
//     specular += w * ks * spec * terminator_fade(N.L)   (spec = 0 unless N.L > 0;
//                 ks = material.specular, or Schlick's W(theta) with schlick_weight)
//     transmitted += w * material.transmission * specular_power(N.H', nt)
// An unlit (CONSTANT) material gets emission and ambient only; with
// vertex_colored_emission the emission is material.emission * color.rgb.
// `eye` is homogeneous (camera.h homogeneous_eye): V = normalize(eye.xyz -
// eye.w P), a point eye with w = 1, an orthographic camera's eye at infinity
// (w = 0, xyz the direction towards it) with the same V everywhere.
LightingTerms shade(const Material& material, const std::vector<Light>& lights, const glm::dvec3& scene_ambient,
                    const SurfacePoint& point, const glm::dvec4& eye,
                    std::optional<SpecularModel> specular_override = std::nullopt);
// A point eye (w = 1).
LightingTerms shade(const Material& material, const std::vector<Light>& lights, const glm::dvec3& scene_ambient,
                    const SurfacePoint& point, const glm::dvec3& eye,
                    std::optional<SpecularModel> specular_override = std::nullopt);

}  // namespace vkphong::reference
