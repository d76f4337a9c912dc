#include "reference/environment.h"

#include <algorithm>
#include <cmath>
#include "util/math_constants.h"

namespace vkphong::reference {
namespace {


// f(w, Omega, L) summed over every texel of the map.
template <typename F>
glm::dvec3 sum_texels(const EnvironmentMap& map, F weight) {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < map.height; ++y) {
    double omega = environment_texel_solid_angle(map.height, map.width, y);
    for (int x = 0; x < map.width; ++x) {
      glm::dvec3 w = environment_direction((x + 0.5) / map.width, (y + 0.5) / map.height);
      double k = weight(w);
      if (k > 0.0) sum += k * omega * map.texel(x, y);
    }
  }
  return sum;
}

// The real SH basis Y_lm(d), l <= 2, in the usual order (00, 1-1, 10, 11, 2-2, 2-1, 20, 21, 22).
std::array<double, 9> sh9_basis(const glm::dvec3& d) {
  return {0.282094791773878, 0.488602511902920 * d.y, 0.488602511902920 * d.z, 0.488602511902920 * d.x,
          1.092548430592079 * d.x * d.y, 1.092548430592079 * d.y * d.z,
          0.315391565252520 * (3.0 * d.z * d.z - 1.0), 1.092548430592079 * d.x * d.z,
          0.546274215296040 * (d.x * d.x - d.y * d.y)};
}

}  // namespace

glm::dvec3 environment_irradiance(const EnvironmentMap& map, const glm::dvec3& N) {
  return sum_texels(map, [&](const glm::dvec3& w) { return std::max(glm::dot(N, w), 0.0); }) / kPi;
}

glm::dvec3 environment_lobe(const EnvironmentMap& map, const glm::dvec3& R, double m) {
  return sum_texels(map, [&](const glm::dvec3& w) {
           double c = glm::dot(R, w);
           return c > 0.0 ? std::pow(c, m) : 0.0;
         }) / kPi;
}

double environment_lobe_exponent(bool blinn, double n) { return blinn ? n / 4.0 : n; }

double environment_lobe_weight(double m) { return 2.0 / (m + 1.0); }

EnvironmentTerms environment_terms(const EnvironmentMap& map, const glm::dvec3& N, const glm::dvec3& V,
                                   const glm::dvec3& kd, const glm::dvec3& ks, double n, bool blinn,
                                   double occlusion) {
  EnvironmentTerms t;
  t.diffuse = occlusion * kd * environment_irradiance(map, N);
  glm::dvec3 R = 2.0 * glm::dot(N, V) * N - V;
  t.specular = ks * environment_lobe(map, R, environment_lobe_exponent(blinn, n));
  return t;
}

Sh9 sh9_project(const EnvironmentMap& map) {
  Sh9 sh{};
  for (int y = 0; y < map.height; ++y) {
    double omega = environment_texel_solid_angle(map.height, map.width, y);
    for (int x = 0; x < map.width; ++x) {
      glm::dvec3 w = environment_direction((x + 0.5) / map.width, (y + 0.5) / map.height);
      std::array<double, 9> b = sh9_basis(w);
      for (int i = 0; i < 9; ++i) sh[i] += b[i] * omega * map.texel(x, y);
    }
  }
  return sh;
}

glm::dvec3 sh9_irradiance(const Sh9& sh, const glm::dvec3& N) {
  static const double kA[9] = {kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};
  std::array<double, 9> b = sh9_basis(N);
  glm::dvec3 e(0.0);
  for (int i = 0; i < 9; ++i) e += kA[i] * b[i] * sh[i];
  return e / kPi;
}

}  // namespace vkphong::reference
