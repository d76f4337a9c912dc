// See gltf_brdf.h: the glTF BRDF and its integrals, in double precision.
#include "reference/gltf_brdf.h"

#include <algorithm>
#include <cmath>
#include "util/math_constants.h"

namespace vkphong::reference {
namespace {


double schlick(double f0, double v_dot_h) { return f0 + (1.0 - f0) * std::pow(1.0 - std::abs(v_dot_h), 5.0); }

// D x V_smith for the GGX lobe (the spec's specular_brdf without F).
double specular_lobe(double alpha, double n_dot_l, double n_dot_v, double n_dot_h) {
  const double a2 = alpha * alpha;
  const double d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  const double D = a2 / (kPi * d * d);
  const double vis = 0.5 / (n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                            n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2));
  return D * vis;
}

}  // namespace

glm::dvec3 gltf_brdf(const PbrSurface& s, const glm::dvec3& L, const glm::dvec3& V) {
  const double n_dot_l = L.z, n_dot_v = V.z;
  if (!(n_dot_l > 0.0) || !(n_dot_v > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 H = glm::normalize(L + V);
  const double v_dot_h = glm::dot(V, H);
  const double m = std::clamp(s.metallic, 0.0, 1.0), r = std::clamp(s.roughness, 0.0, 1.0);
  const double alpha = std::max(r * r, 1e-4);  // a mirror's delta has no pointwise value
  const double spec = specular_lobe(alpha, n_dot_l, n_dot_v, H.z);
  const double fd = schlick(0.04, v_dot_h);
  glm::dvec3 f;
  for (int c = 0; c < 3; ++c) {
    const double dielectric = (1.0 - fd) * s.base[c] / kPi + fd * spec;
    const double metal = schlick(s.base[c], v_dot_h) * spec;
    f[c] = (1.0 - m) * dielectric + m * metal;
  }
  return f;
}

glm::dvec3 gltf_radiance(const PbrSurface& s, const glm::dvec3& L, const glm::dvec3& V, double Il) {
  return gltf_brdf(s, L, V) * (kPi * Il * std::max(L.z, 0.0));
}

glm::dvec3 cosine_weighted_integral(const std::function<glm::dvec3(const glm::dvec3& L)>& h, int rings) {
  const int sectors = 4 * rings;
  const double d_theta = 0.5 * kPi / rings, d_phi = 2.0 * kPi / sectors;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < rings; ++i) {
    const double theta = (i + 0.5) * d_theta;
    const double weight = std::cos(theta) * std::sin(theta) * d_theta * d_phi;  // (N.L) dw
    for (int j = 0; j < sectors; ++j) {
      const double phi = (j + 0.5) * d_phi;
      sum += weight * h(glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  return sum;
}

glm::dvec3 gltf_directional_albedo(const PbrSurface& s, const glm::dvec3& V, int rings) {
  return cosine_weighted_integral([&](const glm::dvec3& L) { return gltf_brdf(s, L, V); }, rings);
}

}  // namespace vkphong::reference
