// The CPU reference of the Phong model. Each term is one small function so a
// test can pin it alone; shade() only combines them. See lighting.h for the
// conventions and docs/lighting.md for where each one comes from.
#include "reference/lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vkphong::reference {

glm::dvec3 LightingTerms::total() const { return emission + ambient + diffuse + specular + transmitted; }

double specular_power(double cosine, double n) {
  // Testing c > 0 before pow() keeps a negative base (undefined in GLSL, NaN in
  // C for non-integer n) from ever reaching pow, and sends pow(0, 0) to 0 as
  // well: with that choice the value is continuous in n at every c > 0 (pow(c, n)
  // -> 1 as n -> 0) and 0 for every c <= 0 whatever n is. Never NaN.
  return cosine > 0.0 ? std::pow(cosine, n) : 0.0;
}

double phong_specular(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V, double n) {
  // R is L mirrored about N (GLSL reflect(-L, N)); unit when N and L are.
  const glm::dvec3 R = 2.0 * glm::dot(N, L) * N - L;
  return specular_power(glm::dot(R, V), n);
}

double blinn_specular(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V, double n) {
  // L = -V makes the half vector vanish; its direction is undefined there and
  // normalising would give NaN. The light then shines straight at the eye from
  // behind the surface point, so no highlight is the honest answer.
  const glm::dvec3 h = L + V;
  const double length = glm::length(h);
  if (length <= kZeroLength) return 0.0;
  return specular_power(glm::dot(N, h / length), n);
}

double terminator_fade(double n_dot_l) {
  // smoothstep(0, w, N.L): 0 at and below the terminator, 1 from N.L = w on.
  const double t = std::clamp(n_dot_l / kTerminatorWidth, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

glm::dvec3 schlick_weight(const glm::dvec3& ks, double n_dot_l) {
  const double m = 1.0 - std::clamp(n_dot_l, 0.0, 1.0);
  return ks + (glm::dvec3(1.0) - ks) * (m * m * m * m * m);
}

glm::dvec3 transmitted_half_vector(const glm::dvec3& L, const glm::dvec3& V, double eta) {
  // The lecture's H' = (-L - eta V) / (eta - 1), normalised. Dividing by
  // (eta - 1) only scales the vector (and flips it for eta < 1); normalising the
  // numerator alone gives the same direction for eta > 1 and stays defined and
  // continuous through eta = 1. The numerator vanishes only for eta = 1 and
  // V = -L (light passing straight through): there H' is the limit from
  // eta > 1 along V = -L, which is L.
  const glm::dvec3 h = -L - eta * V;
  const double length = glm::length(h);
  return length > kZeroLength ? h / length : L;
}

// The switches on the light type have no default: a new type fails the build
// (-Werror=switch) until the reference says how it lights.
double attenuation(const Light& light, double distance) {
  switch (light.type) {
    case LightType::Directional: return 1.0;  // a light at infinity
    case LightType::Point:
    case LightType::Spot: break;
  }
  const double d = distance;
  const glm::dvec3& a = light.attenuation;
  const double denominator = light.custom_attenuation ? a.x + a.y * d + a.z * d * d : d * d;
  // The clamp keeps f finite as d -> 0 (a light on the surface gives 1e12, not
  // Inf); it also catches custom coefficients summing to <= 0, which the loader
  // rejects for a0 = a1 = a2 = 0 but which must not blow up here either.
  double f = 1.0 / std::max(denominator, kMinAttenuationDenominator);
  // KHR_lights_punctual's range window applies to its own 1/d^2 law only; a
  // custom law is the user's whole f(d).
  if (!light.custom_attenuation && light.range > 0.0) {
    const double ratio = d / light.range;
    const double window = std::clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
    f *= window * window;
  }
  return f;
}

namespace {

// KHR_lights_punctual's recommended spot falloff, verbatim: a linear ramp in
// cos(angle) from the outer cone (0) to the inner cone (1), squared.
double smooth_spot(const Light& light, double cd) {
  const double cos_outer = std::cos(light.outer_cone_angle);
  const double cos_inner = std::cos(light.inner_cone_angle);
  const double scale = 1.0 / std::max(kMinSpotCosineSpan, cos_inner - cos_outer);
  const double offset = -cos_outer * scale;
  const double t = std::clamp(cd * scale + offset, 0.0, 1.0);
  return t * t;
}

// Warn's spotlight, (Lpred . -L)^s, cut to zero outside the outer cone
// (scene-format.md: "zero outside outerConeAngle" holds for both models).
double warn_spot(const Light& light, double cd, double s) {
  const double cos_outer = std::cos(light.outer_cone_angle);
  return cd >= cos_outer ? specular_power(cd, s) : 0.0;
}

}  // namespace

double spot_factor(const Light& light, const glm::dvec3& L) {
  switch (light.type) {
    case LightType::Directional:
    case LightType::Point: return 1.0;
    case LightType::Spot: break;
  }
  // Cosine between the spot axis and the ray from the light to the surface.
  const double cd = glm::dot(light.direction, -L);
  return light.spot_exponent ? warn_spot(light, cd, *light.spot_exponent) : smooth_spot(light, cd);
}

LightSample sample_light(const Light& light, const glm::dvec3& position, const glm::dvec3& normal) {
  LightSample sample;
  switch (light.type) {
    case LightType::Directional:
      sample.L = -light.direction;  // direction is the way the light travels
      sample.distance = std::numeric_limits<double>::infinity();
      break;
    case LightType::Point:
    case LightType::Spot: {
      const glm::dvec3 to_light = light.position - position;
      sample.distance = glm::length(to_light);
      // A light on the surface has no direction; take the normal so it lights the
      // point head-on (its attenuation clamps to 1e12 rather than going infinite).
      sample.L = sample.distance <= kZeroLength ? normal : to_light / sample.distance;
      break;
    }
  }
  sample.attenuation = attenuation(light, sample.distance);
  sample.spot = spot_factor(light, sample.L);
  return sample;
}

SpecularModel effective_specular_model(const Material& material, std::optional<SpecularModel> specular_override) {
  if (material.specular_model == SpecularModel::None) return SpecularModel::None;
  return specular_override.value_or(material.specular_model);
}

namespace {

// COLOR_0 tints ka's tinted share (scene.h Material: ka' = u + (ka - u) color).
glm::dvec3 ambient_term(const Material& material, const glm::dvec3& scene_ambient, const glm::dvec3& color) {
  const glm::dvec3 u = material.ambient_untinted();
  return scene_ambient * (u + (material.ambient - u) * color);
}

// Lambert: the light's irradiance on the surface, times kd and the vertex colour.
glm::dvec3 diffuse_term(const Material& material, const glm::dvec3& weight, const glm::dvec3& color, double n_dot_l) {
  return weight * material.diffuse * color * std::max(n_dot_l, 0.0);
}

// The highlight of one light. Zero unless N.L > 0: a surface facing away from a
// light shows no highlight from it (the lecture's formula omits this). The
// vertex colour tints ks's tinted share: ks' = (ks - t) + t color.
glm::dvec3 specular_term(const Material& material, SpecularModel model, const glm::dvec3& weight,
                         const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V, const glm::dvec3& color) {
  const double n_dot_l = glm::dot(N, L);
  if (model == SpecularModel::None || !(n_dot_l > 0.0)) return glm::dvec3(0.0);
  const double spec = model == SpecularModel::Phong ? phong_specular(N, L, V, material.shininess)
                                                    : blinn_specular(N, L, V, material.shininess);
  const glm::dvec3 tinted = material.specular_tinted;
  const glm::dvec3 ks0 = glm::max(material.specular - tinted, 0.0) + tinted * color;
  const glm::dvec3 ks = material.schlick_weight ? schlick_weight(ks0, n_dot_l) : ks0;
  return weight * ks * spec * terminator_fade(n_dot_l);
}

glm::dvec3 transmitted_term(const Material& material, const glm::dvec3& weight, const glm::dvec3& N,
                            const glm::dvec3& L, const glm::dvec3& V) {
  if (material.transmission == glm::dvec3(0.0)) return glm::dvec3(0.0);
  const glm::dvec3 H = transmitted_half_vector(L, V, material.eta2 / material.eta1);
  return weight * material.transmission * specular_power(glm::dot(N, H), material.transmission_exponent);
}

}  // namespace

LightingTerms shade(const Material& material, const std::vector<Light>& lights, const glm::dvec3& scene_ambient,
                    const SurfacePoint& point, const glm::dvec3& eye,
                    std::optional<SpecularModel> specular_override) {
  return shade(material, lights, scene_ambient, point, glm::dvec4(eye, 1.0), specular_override);
}

LightingTerms shade(const Material& material, const std::vector<Light>& lights, const glm::dvec3& scene_ambient,
                    const SurfacePoint& point, const glm::dvec4& eye,
                    std::optional<SpecularModel> specular_override) {
  const glm::dvec3 color(point.color);  // alpha is coverage, not shading
  LightingTerms terms;
  if (material.unlit) {  // KHR_materials_unlit: the base colour x COLOR_0, as emission
    terms.emission = material.diffuse * color;
    return terms;
  }
  // Unlit points and lines: COLOR_0 multiplies the emission too.
  terms.emission = !material.lit && material.vertex_colored_emission ? material.emission * color : material.emission;
  terms.ambient = ambient_term(material, scene_ambient, color);
  if (!material.lit) return terms;  // CONSTANT: emission and ambient only

  const glm::dvec3& N = point.normal;
  const glm::dvec3 V = glm::normalize(glm::dvec3(eye) - eye.w * point.position);
  const SpecularModel model = effective_specular_model(material, specular_override);
  for (const Light& light : lights) {
    const LightSample sample = sample_light(light, point.position, N);
    const glm::dvec3 weight = sample.attenuation * sample.spot * light.intensity;
    terms.diffuse += diffuse_term(material, weight, color, glm::dot(N, sample.L));
    terms.specular += specular_term(material, model, weight, N, sample.L, V, color);
    terms.transmitted += transmitted_term(material, weight, N, sample.L, V);
  }
  return terms;
}

}  // namespace vkphong::reference
