#include "image/flip_compare.h"

#include <cmath>

#include "image/flip_color.h"
#include "image/png.h"
#include "util/error.h"
#include "util/huge_pages.h"

namespace vkphong {

const char* to_string(FlipMode m) {
  switch (m) {
    case FlipMode::Hdr: return "hdr";
    case FlipMode::Preview: return "preview";
    case FlipMode::Display: return "display";
  }
  return "?";
}

const char* to_string(FlipStatistic s) {
  switch (s) {
    case FlipStatistic::Mean: return "mean";
    case FlipStatistic::Median: return "median";
    case FlipStatistic::Max: return "max";
    case FlipStatistic::P99: return "p99";
  }
  return "?";
}

FlipStatistic parse_flip_statistic(const std::string& s) {
  for (FlipStatistic v : {FlipStatistic::Mean, FlipStatistic::Median, FlipStatistic::Max, FlipStatistic::P99})
    if (s == to_string(v)) return v;
  fail(ErrorKind::Usage, "FLIP statistic " + s + ": expected mean, median, max or p99");
}

namespace {

// What the PNG preview shows of a linear value (after its tone curve), back in
// linear: the 8-bit sRGB code the preview writes, decoded.
struct PreviewCurve {
  float decoded[256];
  PreviewCurve() {
    for (int i = 0; i < 256; ++i) decoded[i] = flip::srgb_to_linear(float(i) / 255.0f);
  }
  float operator()(double linear) const { return decoded[linear_to_srgb8(linear)]; }
};

}  // namespace

flip::RgbImage flip_input(const Image& image, const FlipSettings& settings) {
  int c[3] = {image.channel_index("R"), image.channel_index("G"), image.channel_index("B")};
  if (c[0] < 0 || c[1] < 0 || c[2] < 0) {
    const int y = image.channel_index("Y");
    if (y < 0) fail(ErrorKind::Input, "FLIP needs R, G, B or Y channels");
    c[0] = c[1] = c[2] = y;
  }
  static const PreviewCurve preview;
  const double scale = std::exp2(settings.exposure_ev);
  const size_t n = size_t(image.width) * size_t(image.height), nc = image.channels.size();
  flip::RgbImage out{image.width, image.height, huge_page_vector<float>(n * 3)};
  for (size_t p = 0; p < n; ++p)
    for (int k = 0; k < 3; ++k) {
      const float v = image.pixels[p * nc + size_t(c[k])];
      if (!std::isfinite(v)) fail(ErrorKind::Input, "FLIP: the image holds a non-finite value");
      out.rgb[p * 3 + k] = v;
    }
  if (settings.mode == FlipMode::Preview)  // the tone curve sees the whole colour (PBR Neutral mixes channels)
    for (size_t p = 0; p < n; ++p) {
      float* rgb = &out.rgb[p * 3];
      const LinearRgb t = apply_tone_curve(settings.tonemap, {rgb[0] * scale, rgb[1] * scale, rgb[2] * scale});
      for (int k = 0; k < 3; ++k) rgb[k] = preview(t[size_t(k)]);
    }
  return out;
}

flip::RgbView flip_view(const Image& image, const FlipSettings& settings, flip::RgbImage& owned) {
  const int r = image.channel_index("R");
  const bool side_by_side = r >= 0 && image.channel_index("G") == r + 1 && image.channel_index("B") == r + 2;
  if (settings.mode == FlipMode::Preview || !side_by_side) {
    owned = flip_input(image, settings);
    return flip::view_of(owned);
  }
  const size_t n = size_t(image.width) * size_t(image.height), nc = image.channels.size();
  const float* rgb = image.pixels.data() + r;
  for (size_t p = 0; p < n; ++p)
    if (!std::isfinite(rgb[p * nc]) || !std::isfinite(rgb[p * nc + 1]) || !std::isfinite(rgb[p * nc + 2]))
      fail(ErrorKind::Input, "FLIP: the image holds a non-finite value");
  return {image.width, image.height, rgb, nc};
}

double statistic_value(const flip::Statistics& s, FlipStatistic which) {
  switch (which) {
    case FlipStatistic::Mean: return s.mean;
    case FlipStatistic::Median: return s.median;
    case FlipStatistic::Max: return s.max;
    case FlipStatistic::P99: return s.p99;
  }
  return s.mean;
}

Verdict flip_verdict(double value, const FlipThresholds& t) {
  if (value > t.fail) return Verdict::Fail;
  if (value > t.warn) return Verdict::Warn;
  return Verdict::Pass;
}

FlipComparison compare_flip(const Image& reference, const Image& test, const FlipSettings& settings,
                            const FlipThresholds& thresholds) {
  if (reference.width != test.width || reference.height != test.height)
    fail(ErrorKind::Input, "different sizes: " + std::to_string(reference.width) + "x" +
                               std::to_string(reference.height) + " vs " + std::to_string(test.width) + "x" +
                               std::to_string(test.height));
  FlipComparison r;
  r.width = reference.width;
  r.height = reference.height;
  r.settings = settings;
  flip::RgbImage owned_ref, owned_tst;
  const flip::RgbView ref = flip_view(reference, settings, owned_ref), tst = flip_view(test, settings, owned_tst);
  if (settings.mode == FlipMode::Hdr) {
    r.exposures = flip::hdr_exposures(ref);
    r.error = flip::hdr_flip(ref, tst, r.exposures, settings.ppd);
  } else {
    r.error = flip::ldr_flip(ref, tst, settings.ppd);
  }
  r.stats = flip::statistics(r.error);
  r.value = statistic_value(r.stats, thresholds.statistic);
  r.verdict = flip_verdict(r.value, thresholds);
  return r;
}

}  // namespace vkphong
