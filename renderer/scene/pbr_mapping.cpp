#include "scene/pbr_mapping.h"

#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace vkphong {
namespace {

constexpr double kDielectricF0 = 0.04;  // glTF's ior 1.5

double unit(double x) { return std::clamp(std::isfinite(x) ? x : 0.0, 0.0, 1.0); }

}  // namespace

double shininess_from_roughness(double roughness) {
  const double alpha = unit(roughness) * unit(roughness);
  if (!(alpha > 0.0)) return kMaxPbrShininess;
  return std::clamp(2.0 / (alpha * alpha) - 2.0, kMinPbrShininess, kMaxPbrShininess);
}

double pbr_lobe_albedo(double roughness) {
  const double r = unit(roughness);
  // 1 - r^3 (c0 + c1 r + ... + c4 r^4): least squares on the integral at r = 0, 0.01, ..., 1.
  const double loss = r * r * r * (0.7308 + r * (-5.7452 + r * (21.3175 + r * (-24.5617 + r * 8.9528))));
  return std::clamp(1.0 - loss, 0.0, 1.0);
}

double pbr_lobe_scale(double roughness) {
  const double n = shininess_from_roughness(roughness);
  const double own_albedo = 1.0 - std::exp2(-(n + 2.0) / 2.0);
  return (n + 2.0) / 8.0 * pbr_lobe_albedo(roughness) / own_albedo;
}

PhongFromPbr phong_from_metallic_roughness(const glm::dvec3& base, double metallic, double roughness) {
  const double m = unit(metallic), E = pbr_lobe_albedo(roughness), scale = pbr_lobe_scale(roughness);
  const double dielectric = kDielectricF0 * (1.0 - m);  // F0's untinted share
  PhongFromPbr p;
  p.diffuse = (1.0 - kDielectricF0) * (1.0 - m) * base;
  p.specular = (dielectric + m * base) * scale;
  p.specular_tinted = m * base * scale;
  p.ambient = p.diffuse + (dielectric + m * base) * E;
  p.ambient_per_specular = E / scale;
  p.shininess = shininess_from_roughness(roughness);
  return p;
}

PhongFromPbr phong_from_specular_glossiness(const glm::dvec3& diffuse, const glm::dvec3& specular, double glossiness) {
  const double roughness = 1.0 - unit(glossiness);
  const double E = pbr_lobe_albedo(roughness);
  const glm::dvec3 f0 = glm::clamp(specular, 0.0, 1.0);
  PhongFromPbr p;
  p.diffuse = diffuse * (1.0 - std::max({f0.r, f0.g, f0.b}));
  const double scale = pbr_lobe_scale(roughness);
  p.specular = f0 * scale;
  p.ambient = p.diffuse + f0 * E;
  p.ambient_per_specular = E / scale;
  p.shininess = shininess_from_roughness(roughness);
  return p;
}

void set_phong_parameters(const PhongFromPbr& p, Material& m) {
  m.ambient = p.ambient;
  m.diffuse = p.diffuse;
  m.specular = p.specular;
  m.specular_tinted = p.specular_tinted;
  m.ambient_per_specular = p.ambient_per_specular;
  m.shininess = p.shininess;
}

}  // namespace vkphong
