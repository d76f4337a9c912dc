// FLIP's colour-distance scale and the statistics of an error map.
#include "image/flip.h"

#include <algorithm>
#include <cmath>

#include "image/flip_color.h"
#include "util/huge_pages.h"

namespace vkphong::flip {

float max_colour_distance(float exponent) {
  const Colour green = hunt_adjusted(xyz_to_lab(linear_rgb_to_xyz({0.0f, 1.0f, 0.0f})));
  const Colour blue = hunt_adjusted(xyz_to_lab(linear_rgb_to_xyz({0.0f, 0.0f, 1.0f})));
  return std::pow(hyab(green, blue), exponent);
}

Statistics statistics(const std::vector<float>& error) {
  Statistics s;
  if (error.empty()) return s;
  double sum = 0;
  for (float e : error) sum += e;
  s.mean = sum / double(error.size());
  std::vector<float> sorted;
  reserve_huge_pages(sorted, error.size());
  sorted.assign(error.begin(), error.end());
  const auto rank = [&](double q) {
    const size_t r = size_t(std::max(1.0, std::ceil(q * double(sorted.size())))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + r, sorted.end());
    return double(sorted[r]);
  };
  s.median = rank(0.5);
  s.p99 = rank(0.99);
  s.max = *std::max_element(error.begin(), error.end());
  return s;
}

}  // namespace vkphong::flip
