#include "bench/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "image/flip_compare.h"
#include "util/error.h"

namespace vkphong::bench {
namespace {

struct Rgba { int r, g, b, a; };

Rgba channels_of(const Image& im) {
  Rgba c{im.channel_index("R"), im.channel_index("G"), im.channel_index("B"), im.channel_index("A")};
  if (c.r < 0 || c.g < 0 || c.b < 0 || c.a < 0) fail(ErrorKind::Input, "bench: image without R, G, B, A channels");
  return c;
}

}  // namespace

size_t covered_pixels(const Image& image) {
  const Rgba c = channels_of(image);
  size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y, c.a) > 0.5f;
  return n;
}

ErrorStats compare_images(const Image& image, const Image& reference, const std::string& reference_name) {
  if (image.width != reference.width || image.height != reference.height)
    fail(ErrorKind::Input, "bench: image and reference differ in size");
  const Rgba ci = channels_of(image), cr = channels_of(reference);
  ErrorStats s;
  s.reference = reference_name;
  std::vector<double> rel;
  double sum_sq = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool a = image.at(x, y, ci.a) > 0.5f, b = reference.at(x, y, cr.a) > 0.5f;
      if (a != b) ++s.coverage_mismatch;
      if (!a || !b) continue;
      double worst = 0, ref_max = 0;
      const int ic[3] = {ci.r, ci.g, ci.b}, rc[3] = {cr.r, cr.g, cr.b};
      for (int k = 0; k < 3; ++k) {
        const double v = image.at(x, y, ic[k]), r = reference.at(x, y, rc[k]);
        sum_sq += (v - r) * (v - r);
        worst = std::max(worst, std::abs(v - r));
        ref_max = std::max(ref_max, std::abs(r));
      }
      rel.push_back(worst / std::max(ref_max, kRelativeFloor));
    }
  s.compared_pixels = rel.size();
  s.flip_mean = compare_flip(reference, image, FlipSettings{}, FlipThresholds{}).stats.mean;
  if (rel.empty()) return s;
  s.rmse = std::sqrt(sum_sq / (3.0 * double(rel.size())));
  s.max_rel = *std::max_element(rel.begin(), rel.end());
  const size_t rank = size_t(std::ceil(0.99 * double(rel.size()))) - 1;  // nearest rank
  std::nth_element(rel.begin(), rel.begin() + rank, rel.end());
  s.p99_rel = rel[rank];
  return s;
}

}  // namespace vkphong::bench
