// The figures of a comparison as text (idiff's layout), as JSON, and as the
// one verdict line; shared by `vkphong diff` and `vkphong regress`.
#pragma once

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

nlohmann::json diff_json(const CompareResult& r, const CompareThresholds& t, const std::string& a,
                         const std::string& b);
// A number as idiff prints it (%g, 6 significant digits), "inf" for infinity.
std::string fmt(double v);

}  // namespace vkphong::regress
