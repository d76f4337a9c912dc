#include "regress/percentile_check.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "regress/figures.h"
#include "util/error.h"

namespace vkphong::regress {

PercentileCheck read_percentile_check(const nlohmann::json& obj, const std::string& file, const std::string& where) {
  const std::string at = file + ": " + where;
  if (!obj.is_object()) fail(ErrorKind::Input, at + ": expected an object {\"p\": 99, \"max\": T}");
  static const std::set<std::string> kKeys = {"p", "max", "warn"};
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!kKeys.count(it.key())) fail(ErrorKind::Input, at + "." + it.key() + ": unknown key (p, max, warn)");
  auto number = [&](const char* key) {
    const auto& v = obj[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
      fail(ErrorKind::Input, at + "." + key + ": expected a number >= 0");
    return v.get<double>();
  };
  PercentileCheck c;
  if (!obj.contains("max")) fail(ErrorKind::Input, at + ".max: missing (the largest error allowed at the percentile)");
  c.max = number("max");
  if (obj.contains("p")) c.p = number("p");
  if (!(c.p > 0 && c.p <= 100)) fail(ErrorKind::Input, at + ".p: expected a percentile in (0, 100]");
  if (obj.contains("warn")) c.warn = number("warn");
  return c;
}

PercentileResult check_percentile(const CompareResult& r, const std::vector<unsigned char>& ignored,
                                  const PercentileCheck& c) {
  std::vector<float> e;
  e.reserve(r.pixel_error.size());
  for (size_t i = 0; i < r.pixel_error.size(); ++i)
    if (ignored.empty() || !ignored[i]) e.push_back(std::isnan(r.pixel_error[i]) ? INFINITY : r.pixel_error[i]);
  PercentileResult out;
  if (!e.empty()) {
    // Nearest rank: the smallest value with at least p% of the pixels at or below it.
    const size_t rank = size_t(std::max(1.0, std::ceil(c.p / 100.0 * double(e.size()))));
    std::nth_element(e.begin(), e.begin() + (rank - 1), e.end());
    out.value = e[rank - 1];
  }
  out.verdict = out.value > c.max ? Verdict::Fail : (c.warn >= 0 && out.value > c.warn) ? Verdict::Warn : Verdict::Pass;
  if (r.nonfinite_mismatches) out.verdict = Verdict::Fail;  // as idiff's own verdict: never a NaN passed
  return out;
}

std::string percentile_verdict_line(const PercentileResult& r, const PercentileCheck& c) {
  const std::string name = "p" + fmt(c.p) + " " + fmt(r.value);
  switch (r.verdict) {
    case Verdict::Pass: return "PASS: " + name + " <= " + fmt(c.max);
    case Verdict::Warn: return "WARNING: " + name + " over " + fmt(c.warn);
    case Verdict::Fail: return "FAILURE: " + name + " over " + fmt(c.max);
  }
  return "";
}

}  // namespace vkphong::regress
