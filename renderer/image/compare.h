// Image comparison for regression tests: the figures and the verdict of
// OpenImageIO's idiff (2.4), over channels matched by name. Pure: no files,
// no Vulkan. See docs/regression.md for the semantics and where they differ
// from idiff.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "image/image.h"

namespace vkphong {

struct CompareThresholds {
  // A value "fails" when |a-b| > fail and |a-b| > fail_relative * (|a|+|b|)/2;
  // a pixel fails when any of its compared values does (idiff -fail, -failrelative).
  double fail = 1e-6;
  double fail_relative = 0.0;
  double fail_percent = 0.0;  // allowed share of failing pixels, in percent (idiff -failpercent)
  double hard_fail = std::numeric_limits<double>::infinity();  // (idiff -hardfail)
  long long allow_failures = 0;  // failing pixels allowed outright (idiff -allowfailures)
  double warn = 1e-6;
  double warn_relative = 0.0;
  double warn_percent = 0.0;
  double hard_warn = std::numeric_limits<double>::infinity();
};

enum class Verdict { Pass, Warn, Fail };
const char* to_string(Verdict v);

struct CompareResult {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // compared, in A's order
  size_t pixels = 0;                  // width * height
  double mean_error = 0;   // sum |a-b| / (pixels * channels)
  double rms_error = 0;    // sqrt(sum (a-b)^2 / (pixels * channels))
  double psnr = 0;         // 20 log10(peak / rms), peak = max(1, largest value of a or b); inf if rms is 0
  double peak = 1;
  double max_error = 0;    // largest |a-b|; the first in scanline order, channel order
  int max_x = 0, max_y = 0;
  std::string max_channel;
  std::vector<double> max_a, max_b;  // all compared values of that pixel in A and B
  double mean_relative_error = 0;    // mean of |a-b| / ((|a|+|b|)/2) over values (0 where both are 0)
  double max_relative_error = 0;
  size_t nonfinite_mismatches = 0;   // values not both NaN nor the same infinity where one is NaN/Inf
                                     // (error inf; mean, RMS, relative errors inf, PSNR -inf; verdict Fail)
  size_t warn_pixels = 0, fail_pixels = 0;
  double warn_pixel_percent = 0, fail_pixel_percent = 0;
  Verdict verdict = Verdict::Pass;
  // Per pixel, the largest |a-b| over the compared channels (inf for a
  // non-finite mismatch): the heatmap's input. Row 0 at the top.
  std::vector<float> pixel_error;
};

// Compares `a` and `b` over `channels` (empty: every channel, which must then
// be the same set of names in both, in any order). Throws Error(Input) when
// the images cannot be compared: different sizes, a channel missing from
// either, no channels, malformed images. Thresholds must be >= 0 (Usage).
CompareResult compare_images(const Image& a, const Image& b, const CompareThresholds& thresholds,
                             const std::vector<std::string>& channels = {});

// Fail when a value is non-finite in one image only (or +inf against -inf),
// stricter than idiff; otherwise idiff 2.4's verdict from the counts: Fail when more pixels fail than
// allow_failures and (more than fail_percent of them fail or the max error
// exceeds hard_fail); else Warn when more pixels fail than allow_failures and
// (more than warn_percent of pixels warn or the max error exceeds hard_warn);
// else Pass. (Measured against idiff: see docs/regression.md.)
Verdict decide_verdict(const CompareResult& r, const CompareThresholds& t);

}  // namespace vkphong
