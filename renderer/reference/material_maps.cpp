// See material_maps.h: the per-texel material mapping, in double precision.
#include "reference/material_maps.h"

#include <algorithm>
#include <cmath>

namespace vkphong::reference {
namespace {

// The Blinn exponent of a roughness (scene-format.md: n = 2/alpha^2 - 2,
// alpha = roughness^2, clamped to [1, 1e6]; roughness 0 is 1e6).
double exponent_of_roughness(double roughness) {
  const double alpha2 = std::pow(roughness, 4.0);
  if (!(alpha2 > 0.0)) return 1e6;
  return std::min(std::max(2.0 / alpha2 - 2.0, 1.0), 1e6);
}

}  // namespace

Material apply_maps(const Material& material, const MapTexels& texels) {
  Material m = material;
  const bool base = m.has_map(MapSlot::Base), params = m.has_map(MapSlot::Params);
  const glm::dvec3 b = base ? glm::dvec3(texels.base) : glm::dvec3(1.0);
  const glm::dvec4 p = params ? texels.params : glm::dvec4(1.0);
  if (m.texel_model == TexelModel::MetallicRoughness && (base || params)) {
    const glm::dvec3 c = m.pbr_colour * b;
    const double metallic = std::clamp(m.metallic * p.b, 0.0, 1.0);
    m.ambient = c;
    m.diffuse = (1.0 - metallic) * c;
    m.specular = 0.04 * (1.0 - metallic) + metallic * c;
    if (params) m.shininess = exponent_of_roughness(m.roughness * p.g);
  } else if (m.texel_model == TexelModel::SpecularGlossiness && (base || params)) {
    m.diffuse = m.pbr_colour * b;
    if (params) {
      m.specular = m.pbr_specular * glm::dvec3(p);
      m.shininess = exponent_of_roughness(1.0 - std::clamp(m.glossiness * p.a, 0.0, 1.0));
    }
    m.ambient = glm::max(m.diffuse, m.specular);
  } else if (base) {
    m.ambient *= b;
    m.diffuse *= b;
  }
  if (m.has_map(MapSlot::Emissive)) m.emission *= texels.emissive;
  if (m.has_map(MapSlot::Occlusion)) m.ambient *= 1.0 + m.occlusion_strength * (texels.occlusion - 1.0);
  return m;
}

glm::dvec3 apply_normal_map(const glm::dvec3& N, const glm::dvec4& tangent, const glm::dvec3& texel, double scale) {
  glm::dvec3 T = glm::dvec3(tangent) - N * glm::dot(N, glm::dvec3(tangent));
  const double len = glm::length(T);
  if (!(len > 1e-20)) return N;
  T /= len;
  const glm::dvec3 B = glm::cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
  const glm::dvec3 t = 2.0 * texel - 1.0;
  const glm::dvec3 n = T * (scale * t.x) + B * (scale * t.y) + N * t.z;
  const double l = glm::length(n);
  return l > 1e-20 ? n / l : N;
}

}  // namespace vkphong::reference
