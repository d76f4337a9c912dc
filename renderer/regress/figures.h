// The figures of a comparison as text (idiff's layout), as JSON, and as the
// one verdict line; shared by `vkphong diff` and `vkphong regress`.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "image/compare.h"

namespace vkphong::regress {

// idiff's report: "Comparing ...", mean, RMS, PSNR, max error @ (x, y, channel)
// with the values, the relative error, and the pixels over warn and fail.
std::string diff_text_report(const CompareResult& r, const CompareThresholds& t, const std::string& a,
                             const std::string& b);
// "PASS", "WARNING: <why>" or "FAILURE: <why>".
std::string verdict_line(const CompareResult& r, const CompareThresholds& t);
// Every figure and threshold; infinite values (PSNR of identical images, an
// infinite threshold or error) are written as null.
// A figure as JSON: null where it is not finite (JSON has no inf or NaN).
nlohmann::json finite_or_null(double v);

// The figures' and thresholds' JSON keys, one row per field: diff_json and
// results.json write them and --merge reads them back by the same rows.
struct ThresholdNumber {
  const char* key;
  double CompareThresholds::*value;
};
extern const std::array<ThresholdNumber, 8> kThresholdNumbers;  // and "allow_failures", a count
struct FigureNumber {
  const char* key;
  double CompareResult::*value;
};
extern const std::array<FigureNumber, 9> kFigureNumbers;
struct FigureCount {
  const char* key;
  size_t CompareResult::*value;
};
extern const std::array<FigureCount, 4> kFigureCounts;  // and "width", "height", "channels", "max_pixel", "verdict"

// The thresholds by kThresholdNumbers and allow_failures; infinities as null.
nlohmann::json thresholds_json(const CompareThresholds& t);

nlohmann::json diff_json(const CompareResult& r, const CompareThresholds& t, const std::string& a,
                         const std::string& b);
// A number as idiff prints it (%g, 6 significant digits), "inf" for infinity.
std::string fmt(double v);

}  // namespace vkphong::regress
