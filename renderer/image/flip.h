// FLIP, the perceptual difference of a test image against a reference image
// as a viewer flipping between them sees it (Andersson et al., "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020), and HDR-FLIP for
// linear high dynamic range images (Andersson et al., EGSR 2021): LDR-FLIP
// of the pair tone mapped at a range of exposures, the largest per pixel.
// Written after the paper and the reference implementation (NVlabs/flip), whose
// constants it uses so that the figures agree with it; pure, no files.
// docs/regression.md says how vkphong uses it.
#pragma once

#include <cstddef>
#include <vector>

#include "image/flip_filters.h"

namespace vkphong::flip {

// Linear RGB, three floats a pixel, row 0 at the top.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

// Linear RGB read in place: pixel p's R, G, B are data[p * stride + 0, 1, 2]
// (a decoded RGBA image is read with stride 4, not copied: 25 MB of fresh
// memory less per 1080p image, whose first touch costs more than reading it).
// The caller keeps the pixels alive and sized width * height * stride.
struct RgbView {
  int width = 0, height = 0;
  const float* data = nullptr;
  std::size_t stride = 3;
};
// The image as a view; Error(Input) when it is empty or not width * height * 3 floats.
RgbView view_of(const RgbImage& image);

// LDR-FLIP: the per-pixel error in [0, 1] (row 0 at the top) of `test` against
// `reference`, both linear RGB, clamped to [0, 1] first. Same sizes, ppd > 0
// (checked: Error(Usage) / Error(Input)).
std::vector<float> ldr_flip(const RgbImage& reference, const RgbImage& test, float ppd = kDefaultPpd);
std::vector<float> ldr_flip(const RgbView& reference, const RgbView& test, float ppd = kDefaultPpd);

// HDR-FLIP's exposures (in stops): `count` evenly spaced from `start` to `stop`.
struct Exposures {
  float start = 0, stop = 0;
  int count = 2;
  // True where the reference is more than half black, so that the paper's
  // stop exposure (from the median luminance) is infinite: `stop` is then
  // taken from the median of the non-black pixels instead.
  bool median_of_nonblack = false;
};

// The paper's range from the reference image, for the ACES tone mapper:
// start = log2(x85 / Ymax), stop = log2(x85 / Ymedian), where the tone mapper
// maps x85 to 0.85; count = max(2, ceil(stop - start)). An all-black
// reference gives start = stop = 0.
Exposures hdr_exposures(const RgbImage& reference);
Exposures hdr_exposures(const RgbView& reference);

// HDR-FLIP: the maximum over `exposures` of LDR-FLIP between the two images
// scaled by 2^exposure and tone mapped (ACES fit, as the reference implementation).
std::vector<float> hdr_flip(const RgbImage& reference, const RgbImage& test, const Exposures& exposures,
                            float ppd = kDefaultPpd);
std::vector<float> hdr_flip(const RgbView& reference, const RgbView& test, const Exposures& exposures,
                            float ppd = kDefaultPpd);

// The ACES fit as a rational function (c0 x^2 + c1 x + c2) / (c3 x^2 + c4 x + c5),
// with the reference implementation's 0.6 pre-exposure folded in.
inline constexpr float kAcesFit[6] = {0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.0f, 0.6f * 0.6f * 2.43f, 0.6f * 0.59f, 0.14f};

// The ACES filmic fit HDR-FLIP tone maps with, per channel, before clamping
// (inline: LDR-FLIP calls it three times a pixel and exposure).
inline float aces_tone_map(float x) {
  return (x * x * kAcesFit[0] + x * kAcesFit[1] + kAcesFit[2]) / (x * x * kAcesFit[3] + x * kAcesFit[4] + kAcesFit[5]);
}

struct Statistics {
  double mean = 0, median = 0, max = 0, p99 = 0;  // median and p99: nearest rank
};
Statistics statistics(const std::vector<float>& error);

}  // namespace vkphong::flip
