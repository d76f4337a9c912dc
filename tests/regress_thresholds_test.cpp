// The regress thresholds beside idiff's, as a manifest states them: a FLIP
// check (read_flip_check) that passes a one-ulp change of every value and
// fails a highlight moved by 4 pixels; a percentile check (p99) that passes
// speckles on under 1% of the pixels and fails a changed region; masks that
// take pixels out of both. Images: 64x64 linear RGB, a grey ramp with a
// Gaussian highlight (peak 4, sigma 3 pixels), HDR-FLIP at the default ppd.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "image/compare.h"
#include "image/flip_compare.h"
#include "regress/flip_thresholds.h"
#include "regress/masks.h"
#include "regress/percentile_check.h"
#include "util/error.h"

namespace vkphong::regress {
namespace {

Image scene(double highlight_x) {
  Image im;
  im.width = im.height = 64;
  im.channels = {"R", "G", "B"};
  im.pixels.resize(64 * 64 * 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double d2 = (x - highlight_x) * (x - highlight_x) + (y - 32.0) * (y - 32.0);
      const double v = 0.1 + 0.3 * x / 63.0 + 4.0 * std::exp(-d2 / (2 * 3.0 * 3.0));
      for (int c = 0; c < 3; ++c) im.pixels[(y * 64 + x) * 3 + c] = float(v);
    }
  return im;
}

FlipCheck mean_check() {
  return read_flip_check(nlohmann::json{{"statistic", "mean"}, {"fail", 0.002}}, "m.json", "cases[0].flip", FlipCheck{});
}

TEST(RegressFlipThreshold, PassesOneUlpFailsMovedHighlight) {
  const Image golden = scene(32);
  Image ulp = golden;
  for (float& v : ulp.pixels) v = std::nextafter(v, 1e9f);
  const FlipCheck check = mean_check();
  const FlipComparison same = compare_flip(golden, ulp, check.settings, check.thresholds);
  EXPECT_EQ(same.verdict, Verdict::Pass) << "mean FLIP " << same.value;
  EXPECT_LT(same.value, 1e-4);  // one ulp is ~6e-8 relative: invisible
  const FlipComparison moved = compare_flip(golden, scene(36), check.settings, check.thresholds);
  EXPECT_EQ(moved.verdict, Verdict::Fail) << "mean FLIP " << moved.value;
}

TEST(RegressFlipThreshold, MaskOverTheMovedHighlightPasses) {
  const Image golden = scene(32);
  Image moved = scene(36);
  MaskSpec spec;
  spec.rects = {{16, 16, 32, 32}};  // the highlight's old and new place, 5+ sigma around both
  const auto ignored = mask_pixels(spec, 64, 64);
  hide_masked(ignored, golden, moved);
  const FlipCheck check = mean_check();
  FlipComparison f = compare_flip(golden, moved, check.settings, check.thresholds);
  discount_masked(ignored, check.thresholds, f);
  EXPECT_EQ(f.verdict, Verdict::Pass) << "mean FLIP " << f.value;
}

TEST(RegressPercentile, PassesSpecklesFailsARegion) {
  const Image golden = scene(32);
  const PercentileCheck p99 =
      read_percentile_check(nlohmann::json{{"p", 99}, {"max", 0.01}}, "m.json", "cases[0].percentile");
  Image speckled = golden;  // 40 of 4096 pixels (0.98%) off by 0.5
  for (int k = 0; k < 40; ++k) speckled.pixels[size_t(k * 97 % 4096) * 3] += 0.5f;
  CompareThresholds strict;
  const CompareResult s = compare_images(golden, speckled, strict);
  EXPECT_EQ(s.verdict, Verdict::Fail);  // idiff's default fails any speckle
  const PercentileResult ps = check_percentile(s, {}, p99);
  EXPECT_EQ(ps.verdict, Verdict::Pass) << ps.value;
  EXPECT_EQ(ps.value, 0.0);
  Image region = golden;  // a 10x10 block (2.4%) off by 0.02
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) region.pixels[size_t(y * 64 + x) * 3 + 1] += 0.02f;
  const CompareResult r = compare_images(golden, region, strict);
  const PercentileResult pr = check_percentile(r, {}, p99);
  EXPECT_EQ(pr.verdict, Verdict::Fail) << pr.value;
  EXPECT_NEAR(pr.value, 0.02, 1e-6);
  MaskSpec spec;
  spec.rects = {{0, 0, 10, 10}};
  EXPECT_EQ(check_percentile(r, mask_pixels(spec, 64, 64), p99).verdict, Verdict::Pass);
}

TEST(RegressPercentile, ManifestErrorsNameTheKey) {
  EXPECT_THROW(read_percentile_check(nlohmann::json{{"p", 99}}, "m.json", "x"), Error);          // no max
  EXPECT_THROW(read_percentile_check(nlohmann::json{{"p", 0}, {"max", 1}}, "m.json", "x"), Error);  // p out of range
  EXPECT_THROW(read_percentile_check(nlohmann::json{{"max", 1}, {"q", 1}}, "m.json", "x"), Error);  // unknown key
}

}  // namespace
}  // namespace vkphong::regress
