#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "util/error.h"

namespace vkphong {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Warn: return "warn";
    case Verdict::Fail: return "fail";
  }
  return "?";
}

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s.empty() ? "(none)" : s;
}

void check_well_formed(const Image& im, const char* which) {
  if (im.width <= 0 || im.height <= 0 || im.channels.empty() ||
      im.pixels.size() != size_t(im.width) * size_t(im.height) * im.channels.size())
    fail(ErrorKind::Input, std::string("image ") + which + " is malformed or empty");
}

void check_threshold(double v, const char* name) {
  if (!(v >= 0)) fail(ErrorKind::Usage, std::string(name) + " must be a number >= 0");
}

}  // namespace

Verdict decide_verdict(const CompareResult& r, const CompareThresholds& t) {
  // Stricter than idiff: a non-finite difference fails whatever the allowances.
  if (r.nonfinite_mismatches > 0) return Verdict::Fail;
  const double n = double(r.pixels);
  if (r.fail_pixels > size_t(std::max<long long>(0, t.allow_failures))) {
    if (double(r.fail_pixels) > t.fail_percent / 100.0 * n || r.max_error > t.hard_fail) return Verdict::Fail;
    if (double(r.warn_pixels) > t.warn_percent / 100.0 * n || r.max_error > t.hard_warn) return Verdict::Warn;
  }
  return Verdict::Pass;
}

namespace {

// Thresholds in range, both images well formed and of one size.
void check_inputs(const Image& a, const Image& b, const CompareThresholds& t) {
  check_threshold(t.fail, "fail threshold");
  check_threshold(t.fail_relative, "fail relative threshold");
  check_threshold(t.fail_percent, "fail percent");
  check_threshold(t.hard_fail, "hard fail threshold");
  check_threshold(t.warn, "warn threshold");
  check_threshold(t.warn_relative, "warn relative threshold");
  check_threshold(t.warn_percent, "warn percent");
  check_threshold(t.hard_warn, "hard warn threshold");
  check_well_formed(a, "A");
  check_well_formed(b, "B");
  if (a.width != b.width || a.height != b.height)
    fail(ErrorKind::Input, "different sizes: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
                               std::to_string(b.width) + "x" + std::to_string(b.height));
}

// The channels compared: `channels` (each in both images, once), or all of
// them when both images have the same set.
std::vector<std::string> compared_channels(const Image& a, const Image& b, const std::vector<std::string>& channels) {
  if (channels.empty()) {
    std::set<std::string> sa(a.channels.begin(), a.channels.end()), sb(b.channels.begin(), b.channels.end());
    if (sa != sb) {
      std::vector<std::string> only_a, only_b;
      for (const auto& c : a.channels)
        if (!sb.count(c)) only_a.push_back(c);
      for (const auto& c : b.channels)
        if (!sa.count(c)) only_b.push_back(c);
      fail(ErrorKind::Input, "different channels: only in A: " + join(only_a) + "; only in B: " + join(only_b) +
                                 " (choose the shared ones with --channels)");
    }
    return a.channels;
  } else {
    for (const auto& c : channels) {
      if (a.channel_index(c) < 0) fail(ErrorKind::Input, "channel " + c + " is not in A (" + join(a.channels) + ")");
      if (b.channel_index(c) < 0) fail(ErrorKind::Input, "channel " + c + " is not in B (" + join(b.channels) + ")");
      if (std::count(channels.begin(), channels.end(), c) > 1) fail(ErrorKind::Usage, "channel " + c + " named twice");
    }
    return channels;
  }
}

}  // namespace

namespace {

// The running figures over every compared value, as idiff accumulates them.
struct Accumulator {
  const CompareThresholds& t;
  CompareResult& r;
  double sum = 0, sum_sq = 0, sum_rel = 0, peak = 1.0, max_error = 0;
  size_t max_pixel = 0;
  int max_c = 0;

  // One pixel's values (a and b at the compared channels); returns its largest difference.
  float add_pixel(size_t p, const std::vector<double>& va, const std::vector<double>& vb) {
    bool warned = false, failed = false;
    float pixel_max = 0;
    const auto count = [&](bool warn, bool fail) {
      if (warn && !warned) ++r.warn_pixels, warned = true;
      if (fail && !failed) ++r.fail_pixels, failed = true;
    };
    for (size_t c = 0; c < va.size(); ++c) {
      if (!std::isfinite(va[c]) || !std::isfinite(vb[c])) {
        // NaN matches NaN and an infinity the same infinity (+inf vs -inf does
        // not: idiff 2.4 passes that, max error 0); any other mix is an
        // infinite error. Unlike idiff (which counts only some of them), every
        // such value fails and warns, and makes the mean, RMS and relative
        // figures infinite (idiff reports a mean of 0 for them).
        if ((std::isnan(va[c]) && std::isnan(vb[c])) || va[c] == vb[c]) continue;
        ++r.nonfinite_mismatches;
        pixel_max = std::numeric_limits<float>::infinity();
        count(true, true);
        if (std::isfinite(max_error)) note_max(std::numeric_limits<double>::infinity(), p, c);
        continue;
      }
      peak = std::max(peak, std::max(va[c], vb[c]));
      // idiff computes the difference of two floats in float, then widens it.
      const double f = std::fabs(double(float(va[c]) - float(vb[c])));
      sum += f;
      sum_sq += f * f;
      const double mean_abs = 0.5 * (std::fabs(va[c]) + std::fabs(vb[c]));
      const double rel = mean_abs > 0 ? f / mean_abs : 0.0;
      sum_rel += rel;
      r.max_relative_error = std::max(r.max_relative_error, rel);
      if (f > max_error) note_max(f, p, c);
      pixel_max = std::max(pixel_max, float(f));
      count(f > t.warn && f > t.warn_relative * mean_abs, f > t.fail && f > t.fail_relative * mean_abs);
    }
    return pixel_max;
  }

  void note_max(double error, size_t p, size_t c) {
    max_error = error;
    max_pixel = p;
    max_c = int(c);
  }

  // The means, RMS, PSNR and the largest difference's place, into r.
  void finish(size_t channel_count) {
    const double nvals = double(r.pixels) * double(channel_count);
    const double inf = std::numeric_limits<double>::infinity();
    const bool nonfinite = r.nonfinite_mismatches > 0;
    r.mean_error = nonfinite ? inf : sum / nvals;
    r.rms_error = nonfinite ? inf : std::sqrt(sum_sq / nvals);
    r.peak = peak;
    r.psnr = nonfinite ? -inf : r.rms_error > 0 ? 20.0 * std::log10(peak / r.rms_error) : inf;
    r.mean_relative_error = nonfinite ? inf : sum_rel / nvals;
    if (nonfinite) r.max_relative_error = inf;
    r.max_error = max_error;
    r.max_x = int(max_pixel % size_t(r.width));
    r.max_y = int(max_pixel / size_t(r.width));
    r.max_channel = r.channels[size_t(max_c)];
    r.warn_pixel_percent = 100.0 * double(r.warn_pixels) / double(r.pixels);
    r.fail_pixel_percent = 100.0 * double(r.fail_pixels) / double(r.pixels);
  }
};

}  // namespace

CompareResult compare_images(const Image& a, const Image& b, const CompareThresholds& t,
                             const std::vector<std::string>& channels) {
  check_inputs(a, b, t);

  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  r.pixels = size_t(a.width) * size_t(a.height);
  r.channels = compared_channels(a, b, channels);

  const size_t nc = r.channels.size(), na = a.channels.size(), nb = b.channels.size();
  std::vector<int> ia(nc), ib(nc);
  for (size_t c = 0; c < nc; ++c) {
    ia[c] = a.channel_index(r.channels[c]);
    ib[c] = b.channel_index(r.channels[c]);
  }
  r.pixel_error.assign(r.pixels, 0.0f);
  Accumulator acc{t, r};
  std::vector<double> va(nc), vb(nc);
  for (size_t p = 0; p < r.pixels; ++p) {
    for (size_t c = 0; c < nc; ++c) {
      va[c] = a.pixels[p * na + size_t(ia[c])];
      vb[c] = b.pixels[p * nb + size_t(ib[c])];
    }
    r.pixel_error[p] = acc.add_pixel(p, va, vb);
  }
  acc.finish(nc);
  for (size_t c = 0; c < nc; ++c) {
    r.max_a.push_back(a.pixels[acc.max_pixel * na + size_t(ia[c])]);
    r.max_b.push_back(b.pixels[acc.max_pixel * nb + size_t(ib[c])]);
  }
  r.verdict = decide_verdict(r, t);
  return r;
}

}  // namespace vkphong
