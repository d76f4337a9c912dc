// The error of a rendered image against a reference image of the same size,
// over the pixels both cover (A > 0.5 in both):
//   rmse    = sqrt(mean over those pixels and R, G, B of (c - c_ref)^2)
//   rel     = max_c |c - c_ref| / max(max_c c_ref, kRelativeFloor), per pixel
//   max_rel, p99_rel = the maximum and the 99th percentile (nearest rank) of rel.
// Pixels covered by one image only are counted in coverage_mismatch (the mesh's
// silhouette against the exact sphere's), not in the error.
//   flip_mean = the mean HDR-FLIP (image/flip.h, default viewing setup) of the
//   whole frame against the reference: what a viewer flipping between the
//   two would see, silhouettes included.
#pragma once

#include <cstddef>
#include <string>

#include "image/image.h"

namespace vkphong::bench {

inline constexpr double kRelativeFloor = 1e-3;  // below this reference value, the error is taken as absolute

struct ErrorStats {
  std::string reference;        // e.g. "phong-fp64-mesh", "exact-sphere"
  double rmse = 0, max_rel = 0, p99_rel = 0;
  double flip_mean = 0;
  size_t compared_pixels = 0, coverage_mismatch = 0;
};

ErrorStats compare_images(const Image& image, const Image& reference, const std::string& reference_name);

// Pixels with A > 0.5.
size_t covered_pixels(const Image& image);

}  // namespace vkphong::bench
