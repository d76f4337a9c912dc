// A regress case's percentile check (manifest key "percentile", in "defaults"
// or a case): {"p": 99, "max": T, "warn": W}. The p-th percentile (nearest
// rank) of the per-pixel error idiff measures (the largest |golden - new|
// over the compared channels; masked pixels left out) must not exceed T:
// a few speckles pass, a changed region does not. When present it decides
// the case instead of idiff's verdict (idiff's figures are still reported);
// with "flip" too, the worse of the two decides.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/compare.h"

namespace vkphong::regress {

struct PercentileCheck {
  double p = 99;     // in (0, 100]
  double max = 0;    // fail above
  double warn = -1;  // warn above; < 0: no warning level
};

PercentileCheck read_percentile_check(const nlohmann::json& obj, const std::string& file, const std::string& where);

struct PercentileResult {
  double value = 0;
  Verdict verdict = Verdict::Pass;
};

// Over r.pixel_error where `ignored` is 0 (`ignored` empty: every pixel).
PercentileResult check_percentile(const CompareResult& r, const std::vector<unsigned char>& ignored,
                                  const PercentileCheck& c);
// "PASS: p99 0.0012 <= 0.01", "FAILURE: p99 0.3 over 0.01", "WARNING: ...".
std::string percentile_verdict_line(const PercentileResult& r, const PercentileCheck& c);

}  // namespace vkphong::regress
