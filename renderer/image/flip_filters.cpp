#include "image/flip_filters.h"

#include <algorithm>
#include <cmath>

namespace vkphong::flip {
namespace {

constexpr float kPi = 3.14159265358979f;

// The contrast sensitivity functions of the paper as Gaussians in the spatial
// domain, a sqrt(pi / b) exp(-pi^2 x^2 / b) (x in degrees), per channel:
// achromatic (a1, b1), red-green (a1, b1), blue-yellow (a1, b1) + (a2, b2).
struct CsfConstants {
  float a1, b1, a2, b2;
};
constexpr CsfConstants kAchromatic{1.0f, 0.0047f, 0.0f, 1.0e-5f};
constexpr CsfConstants kRedGreen{1.0f, 0.0053f, 0.0f, 1.0e-5f};
constexpr CsfConstants kBlueYellow{34.1f, 0.04f, 13.5f, 0.025f};
constexpr float kFeatureWidthDegrees = 0.082f;

float csf_gaussian(float x2, float a, float b) { return a * std::sqrt(kPi / b) * std::exp(-kPi * kPi * x2 / b); }
// The square root of the amplitude: a 2D Gaussian as a product of two 1D ones.
float csf_gaussian_factor(float x2, float a, float b) {
  return std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPi * kPi * x2 / b);
}

// Three standard deviations of the widest Gaussian (b = 0.04), in pixels.
int spatial_radius(float ppd) {
  const float widest_b = std::max({kAchromatic.b1, kRedGreen.b1, kBlueYellow.b1, kAchromatic.b2, kRedGreen.b2,
                                   kBlueYellow.b2});
  return int(std::ceil(3.0f * std::sqrt(widest_b / (2.0f * kPi * kPi)) * ppd));
}

void scale(std::vector<float>& v, float factor) {
  for (float& w : v) w *= factor;
}

float sum(const std::vector<float>& v) {
  float s = 0;
  for (float w : v) s += w;
  return s;
}

// Divides the positive weights by their sum and the negative ones by their
// magnitudes' sum, so that a derivative filter responds alike on both sides.
void normalise_lobes(std::vector<float>& v) {
  float positive = 0, negative = 0;
  for (float w : v) (w > 0 ? positive : negative) += std::fabs(w);
  for (float& w : v) w /= w > 0 ? positive : negative;
}

}  // namespace

float pixels_per_degree(float distance_m, float resolution_x, float monitor_width_m) {
  return distance_m * (resolution_x / monitor_width_m) * (kPi / 180.0f);
}

SpatialFilters spatial_filters(float ppd) {
  SpatialFilters f;
  f.radius = spatial_radius(ppd);
  for (int i = -f.radius; i <= f.radius; ++i) {
    const float x = float(i) / ppd, x2 = x * x;
    f.y.push_back(csf_gaussian(x2, kAchromatic.a1, kAchromatic.b1));
    f.cx.push_back(csf_gaussian(x2, kRedGreen.a1, kRedGreen.b1));
    f.cz1.push_back(csf_gaussian_factor(x2, kBlueYellow.a1, kBlueYellow.b1));
    f.cz2.push_back(csf_gaussian_factor(x2, kBlueYellow.a2, kBlueYellow.b2));
  }
  scale(f.y, 1.0f / sum(f.y));
  scale(f.cx, 1.0f / sum(f.cx));
  // Blue-yellow's 2D filter is cz1 x cz1 + cz2 x cz2: normalised as a whole.
  const float s1 = sum(f.cz1), s2 = sum(f.cz2), cz_norm = 1.0f / std::sqrt(s1 * s1 + s2 * s2);
  scale(f.cz1, cz_norm);
  scale(f.cz2, cz_norm);
  return f;
}

FeatureFilters feature_filters(float ppd) {
  const float sd = 0.5f * kFeatureWidthDegrees * ppd;
  FeatureFilters f;
  f.radius = int(std::ceil(3.0f * sd));
  for (int i = -f.radius; i <= f.radius; ++i) {
    const float x = float(i), g = std::exp(-(x * x) / (2.0f * sd * sd));
    f.gauss.push_back(g);
    f.d1.push_back(-x * g);
    f.d2.push_back((x * x / (sd * sd) - 1.0f) * g);
  }
  scale(f.gauss, 1.0f / sum(f.gauss));
  normalise_lobes(f.d1);
  normalise_lobes(f.d2);
  return f;
}

}  // namespace vkphong::flip
