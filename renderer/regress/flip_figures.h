// The figures of a FLIP comparison (image/flip_compare.h) as text, JSON and
// a verdict line; shared by `vkphong diff --metric flip` and `regress`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "image/flip_compare.h"

namespace vkphong::regress {

// "  FLIP (hdr, 67.02 ppd, 14 exposures -12.5 to 0.94): mean ..., median ..., p99 ..., max ..."
std::string flip_text_report(const FlipComparison& r, const FlipThresholds& t);
// "PASS", "WARNING: FLIP mean 0.03 over 0.02", "FAILURE: FLIP mean 0.07 over 0.05".
std::string flip_verdict_line(const FlipComparison& r, const FlipThresholds& t);
// {"mean", "median", "max", "p99", "statistic", "value", "fail", "warn", "verdict",
//  "mode", "ppd", and for HDR "exposures": {"start", "stop", "count", "median_of_nonblack"}}
nlohmann::json flip_json(const FlipComparison& r, const FlipThresholds& t);

}  // namespace vkphong::regress
