#include "regress/figures.h"

#include <cmath>
#include <cstdio>

namespace vkphong::regress {

std::string fmt(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

namespace {

std::string percent(double p) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3g", p);
  return buf;
}

std::string values(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i]);
  return s;
}

}  // namespace

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string diff_text_report(const CompareResult& r, const CompareThresholds& t, const std::string& a,
                             const std::string& b) {
  std::string s = "Comparing \"" + a + "\" and \"" + b + "\"\n";
  std::string channels;
  for (const auto& c : r.channels) channels += (channels.empty() ? "" : ",") + c;
  s += "  " + std::to_string(r.width) + "x" + std::to_string(r.height) + ", channels " + channels + "\n";
  s += "  Mean error = " + fmt(r.mean_error) + "\n";
  s += "  RMS error = " + fmt(r.rms_error) + "\n";
  s += "  Peak SNR = " + fmt(r.psnr) + "\n";
  s += "  Max error  = " + fmt(r.max_error);
  if (r.max_error != 0)
    s += " @ (" + std::to_string(r.max_x) + ", " + std::to_string(r.max_y) + ", " + r.max_channel +
         ")  values are " + values(r.max_a) + " vs " + values(r.max_b);
  s += "\n";
  s += "  Relative error: mean " + fmt(r.mean_relative_error) + ", max " + fmt(r.max_relative_error) + "\n";
  if (r.nonfinite_mismatches)
    s += "  " + std::to_string(r.nonfinite_mismatches) + " value(s) NaN or Inf in one image only\n";
  s += "  " + std::to_string(r.warn_pixels) + " pixels (" + percent(r.warn_pixel_percent) + "%) over " + fmt(t.warn) +
       "\n";
  s += "  " + std::to_string(r.fail_pixels) + " pixels (" + percent(r.fail_pixel_percent) + "%) over " + fmt(t.fail) +
       "\n";
  return s;
}

std::string verdict_line(const CompareResult& r, const CompareThresholds& t) {
  const std::string over = std::to_string(r.fail_pixels) + " pixels (" + percent(r.fail_pixel_percent) +
                           "%) over " + fmt(t.fail);
  switch (r.verdict) {
    case Verdict::Pass:
      return "PASS";
    case Verdict::Warn:
      return "WARNING: " + over + ", within the allowed " + fmt(t.fail_percent) + "%; max error " +
             fmt(r.max_error);
    case Verdict::Fail:
      if (double(r.fail_pixels) > t.fail_percent / 100.0 * double(r.pixels))
        return "FAILURE: " + over + ", more than the allowed " + fmt(t.fail_percent) + "%; max error " +
               fmt(r.max_error) + " at (" + std::to_string(r.max_x) + ", " + std::to_string(r.max_y) + ", " +
               r.max_channel + ")";
      return "FAILURE: max error " + fmt(r.max_error) + " at (" + std::to_string(r.max_x) + ", " +
             std::to_string(r.max_y) + ", " + r.max_channel + ") over the hard limit " + fmt(t.hard_fail);
  }
  return "?";
}

const std::array<ThresholdNumber, 8> kThresholdNumbers = {{{"fail", &CompareThresholds::fail},
                                                             {"fail_relative", &CompareThresholds::fail_relative},
                                                             {"fail_percent", &CompareThresholds::fail_percent},
                                                             {"hard_fail", &CompareThresholds::hard_fail},
                                                             {"warn", &CompareThresholds::warn},
                                                             {"warn_relative", &CompareThresholds::warn_relative},
                                                             {"warn_percent", &CompareThresholds::warn_percent},
                                                             {"hard_warn", &CompareThresholds::hard_warn}}};

const std::array<FigureNumber, 9> kFigureNumbers = {{{"mean_error", &CompareResult::mean_error},
                                                     {"rms_error", &CompareResult::rms_error},
                                                     {"psnr", &CompareResult::psnr},
                                                     {"peak", &CompareResult::peak},
                                                     {"max_error", &CompareResult::max_error},
                                                     {"mean_relative_error", &CompareResult::mean_relative_error},
                                                     {"max_relative_error", &CompareResult::max_relative_error},
                                                     {"warn_pixel_percent", &CompareResult::warn_pixel_percent},
                                                     {"fail_pixel_percent", &CompareResult::fail_pixel_percent}}};

const std::array<FigureCount, 4> kFigureCounts = {{{"nonfinite_mismatches", &CompareResult::nonfinite_mismatches},
                                                   {"pixels", &CompareResult::pixels},
                                                   {"warn_pixels", &CompareResult::warn_pixels},
                                                   {"fail_pixels", &CompareResult::fail_pixels}}};

nlohmann::json thresholds_json(const CompareThresholds& t) {
  nlohmann::json j;
  for (const auto& f : kThresholdNumbers) j[f.key] = finite_or_null(t.*f.value);
  j["allow_failures"] = t.allow_failures;
  return j;
}

nlohmann::json diff_json(const CompareResult& r, const CompareThresholds& t, const std::string& a,
                         const std::string& b) {
  nlohmann::json j;
  j["a"] = a;
  j["b"] = b;
  j["width"] = r.width;
  j["height"] = r.height;
  j["channels"] = r.channels;
  j["verdict"] = to_string(r.verdict);
  for (const auto& f : kFigureNumbers) j[f.key] = finite_or_null(r.*f.value);
  for (const auto& f : kFigureCounts) j[f.key] = r.*f.value;
  j["max_pixel"] = {{"x", r.max_x}, {"y", r.max_y}, {"channel", r.max_channel}};
  j["max_values"] = {{"a", r.max_a}, {"b", r.max_b}};
  j["thresholds"] = thresholds_json(t);
  return j;
}

}  // namespace vkphong::regress
