// The separable convolution kernels of FLIP, sampled at the pixel pitch the
// viewing conditions give (pixels per degree of visual angle):
//  - the contrast sensitivity filters of the opponent channels (Gaussians in
//    degrees; blue-yellow's is a sum of two, which factors into two separable
//    pairs whose products add up to it), and
//  - the feature filters: a Gaussian of standard deviation 0.5 w (w = 0.082
//    degrees) with its first and second derivatives, which detect edges and
//    points in the achromatic channel.
#pragma once

#include <vector>

namespace vkphong::flip {

// 0.7 m from a 0.7 m wide monitor of 3840 pixels: the FLIP paper's and its
// reference implementation's default viewing setup (67.02 pixels per degree).
float pixels_per_degree(float distance_m, float resolution_x, float monitor_width_m);
inline const float kDefaultPpd = pixels_per_degree(0.7f, 3840.0f, 0.7f);

struct SpatialFilters {
  int radius = 0;                       // each kernel has 2 radius + 1 taps
  std::vector<float> y, cx, cz1, cz2;   // achromatic, red-green, blue-yellow's two factors
};

struct FeatureFilters {
  int radius = 0;
  std::vector<float> gauss, d1, d2;     // Gaussian; 1st, 2nd derivative (positive and negative lobes each sum to +-1)
};

SpatialFilters spatial_filters(float ppd);
FeatureFilters feature_filters(float ppd);

}  // namespace vkphong::flip
