#include "regress/flip_figures.h"

#include "regress/figures.h"

namespace vkphong::regress {

std::string flip_text_report(const FlipComparison& r, const FlipThresholds& t) {
  std::string s = "  FLIP (" + std::string(to_string(r.settings.mode)) + ", " + fmt(r.settings.ppd) + " ppd";
  if (r.settings.mode == FlipMode::Hdr)
    s += ", " + std::to_string(r.exposures.count) + " exposures " + fmt(r.exposures.start) + " to " +
         fmt(r.exposures.stop) + (r.exposures.median_of_nonblack ? " (stop from the non-black pixels' median)" : "");
  s += "): mean " + fmt(r.stats.mean) + ", median " + fmt(r.stats.median) + ", p99 " + fmt(r.stats.p99) + ", max " +
       fmt(r.stats.max) + "\n";
  s += "  FLIP " + std::string(to_string(t.statistic)) + " thresholds: warn " + fmt(t.warn) + ", fail " +
       fmt(t.fail) + "\n";
  return s;
}

std::string flip_verdict_line(const FlipComparison& r, const FlipThresholds& t) {
  const std::string what = "FLIP " + std::string(to_string(t.statistic)) + " " + fmt(r.value);
  switch (r.verdict) {
    case Verdict::Fail: return "FAILURE: " + what + " over " + fmt(t.fail);
    case Verdict::Warn: return "WARNING: " + what + " over " + fmt(t.warn);
    case Verdict::Pass: break;
  }
  return "PASS";
}

nlohmann::json flip_json(const FlipComparison& r, const FlipThresholds& t) {
  nlohmann::json j{{"mean", r.stats.mean},
                   {"median", r.stats.median},
                   {"max", r.stats.max},
                   {"p99", r.stats.p99},
                   {"statistic", to_string(t.statistic)},
                   {"value", r.value},
                   {"fail", t.fail},
                   {"warn", t.warn},
                   {"verdict", to_string(r.verdict)},
                   {"mode", to_string(r.settings.mode)},
                   {"ppd", r.settings.ppd}};
  if (r.settings.mode == FlipMode::Hdr)
    j["exposures"] = {{"start", r.exposures.start},
                      {"stop", r.exposures.stop},
                      {"count", r.exposures.count},
                      {"median_of_nonblack", r.exposures.median_of_nonblack}};
  if (r.settings.mode == FlipMode::Preview) j["exposure_ev"] = r.settings.exposure_ev;
  return j;
}

}  // namespace vkphong::regress
