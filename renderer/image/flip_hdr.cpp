// HDR-FLIP: the exposure range from the reference image, the tone mapper, and
// the maximum of LDR-FLIP over the exposures (Andersson et al. 2021).
#include <algorithm>
#include <cmath>

#include "image/flip.h"
#include "image/flip_color.h"
#include "image/flip_ldr.h"
#include "util/huge_pages.h"

namespace vkphong::flip {
namespace {

// The input the tone mapper maps to `target`: the larger root of
// (c0 - t c3) x^2 + (c1 - t c4) x + (c2 - t c5) = 0.
float tone_map_inverse(float target) {
  const float a = kAcesFit[0] - target * kAcesFit[3], b = kAcesFit[1] - target * kAcesFit[4], c = kAcesFit[2] - target * kAcesFit[5];
  if (a == 0.0f) return -c / b;
  const float d1 = -0.5f * (b / a), d2 = std::sqrt(d1 * d1 - c / a);
  return d1 + d2;
}

}  // namespace

Exposures hdr_exposures(const RgbView& reference) {
  std::vector<float> lum = huge_page_vector<float>(size_t(reference.width) * size_t(reference.height));
  float ymax = 0;
  for (size_t p = 0; p < lum.size(); ++p) {
    const float* rgb = reference.data + p * reference.stride;
    lum[p] = luminance({rgb[0], rgb[1], rgb[2]});
    ymax = std::max(ymax, lum[p]);
  }
  Exposures e;
  if (!(ymax > 0)) return e;  // nothing lit: any exposure shows black
  // The upper median, as the reference implementation's nth_element at n / 2.
  std::nth_element(lum.begin(), lum.begin() + lum.size() / 2, lum.end());
  float median = lum[lum.size() / 2];
  if (!(median > 0)) {
    e.median_of_nonblack = true;
    lum.erase(std::remove_if(lum.begin(), lum.end(), [](float v) { return !(v > 0); }), lum.end());
    std::nth_element(lum.begin(), lum.begin() + lum.size() / 2, lum.end());
    median = lum[lum.size() / 2];
  }
  const float x85 = tone_map_inverse(0.85f);
  e.start = std::log2(x85 / ymax);
  e.stop = std::log2(x85 / median);
  e.count = int(std::max(2.0f, std::ceil(e.stop - e.start)));
  return e;
}

Exposures hdr_exposures(const RgbImage& reference) { return hdr_exposures(view_of(reference)); }

std::vector<float> hdr_flip(const RgbImage& reference, const RgbImage& test, const Exposures& exposures, float ppd) {
  return hdr_flip(view_of(reference), view_of(test), exposures, ppd);
}

std::vector<float> hdr_flip(const RgbView& reference, const RgbView& test, const Exposures& exposures, float ppd) {
  std::vector<float> worst = huge_page_vector<float>(size_t(reference.width) * size_t(reference.height), 0.0f);
  const int n = std::max(2, exposures.count);
  const float step = (exposures.stop - exposures.start) / float(n - 1);
  for (int i = 0; i < n; ++i)
    ldr_flip_max_into(reference, test, ppd, ToneMapStep{true, std::pow(2.0f, exposures.start + float(i) * step)}, worst);
  return worst;
}

}  // namespace vkphong::flip
