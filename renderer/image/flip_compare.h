// FLIP as a comparison of two vkphong images with a verdict, shared by
// `vkphong diff --metric flip`, `regress` and `bench`: which FLIP an image
// pair gets (HDR-FLIP for linear EXRs, LDR-FLIP for display images), its
// statistics, and the thresholds on one of them.
#pragma once

#include "image/tonemap.h"

#include <string>
#include <vector>

#include "image/compare.h"
#include "image/flip.h"
#include "image/image.h"

namespace vkphong {

enum class FlipMode {
  Hdr,      // linear radiance: HDR-FLIP, exposures from the reference
  Preview,  // linear radiance seen through render's PNG preview (exposure, clamp, 8-bit sRGB): LDR-FLIP
  Display,  // already display values (a PNG decoded to linear): LDR-FLIP
};
const char* to_string(FlipMode m);

enum class FlipStatistic { Mean, Median, Max, P99 };
const char* to_string(FlipStatistic s);
// "mean", "median", "max", "p99"; Error(Usage) for anything else.
FlipStatistic parse_flip_statistic(const std::string& s);

struct FlipSettings {
  FlipMode mode = FlipMode::Hdr;
  float ppd = flip::kDefaultPpd;
  double exposure_ev = 0;  // Preview only: the preview's --exposure
  ToneCurve tonemap = ToneCurve::Neutral;  // Preview only: the preview's --tonemap (render's default)
};

struct FlipThresholds {
  FlipStatistic statistic = FlipStatistic::Mean;
  double fail = 0.05, warn = 0.02;  // fail when the statistic exceeds `fail`, warn above `warn`
};

struct FlipComparison {
  int width = 0, height = 0;
  FlipSettings settings;
  flip::Exposures exposures;  // Hdr only
  flip::Statistics stats;
  double value = 0;           // the thresholded statistic
  Verdict verdict = Verdict::Pass;
  std::vector<float> error;   // per pixel, row 0 at the top
};

// R, G, B (or Y as grey) of `image` as FLIP's linear RGB input for `mode`.
// Error(Input) for missing channels or non-finite values.
flip::RgbImage flip_input(const Image& image, const FlipSettings& settings);

// The same input without a copy where the image holds R, G, B side by side
// and `mode` shows them as they are (Hdr, Display): a view of its pixels;
// else flip_input's copy, kept in `owned`. Checked as flip_input.
flip::RgbView flip_view(const Image& image, const FlipSettings& settings, flip::RgbImage& owned);

// FLIP of `test` against `reference` (sizes must match: Error(Input)).
FlipComparison compare_flip(const Image& reference, const Image& test, const FlipSettings& settings,
                            const FlipThresholds& thresholds);

double statistic_value(const flip::Statistics& s, FlipStatistic which);
Verdict flip_verdict(double value, const FlipThresholds& t);

}  // namespace vkphong
