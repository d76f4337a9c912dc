// A regress case's FLIP check (manifest key "flip", in "defaults" or a case):
// when present, FLIP of the new image against the golden decides the case,
// and idiff's figures are still reported. Format in docs/regression.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "image/flip_compare.h"

namespace vkphong::regress {

struct FlipCheck {
  FlipSettings settings;      // mode hdr | preview, ppd
  FlipThresholds thresholds;  // statistic, fail, warn
};

// {"statistic": "mean", "fail": 0.05, "warn": 0.02, "ppd": 67.02, "mode": "hdr"}, each key
// optional and merged over `fallback`. Error(Input) "<file>: <where>.<key>: ..." for bad values.
FlipCheck read_flip_check(const nlohmann::json& obj, const std::string& file, const std::string& where,
                          FlipCheck fallback);

}  // namespace vkphong::regress
