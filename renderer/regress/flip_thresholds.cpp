#include "regress/flip_thresholds.h"

#include <cmath>
#include <set>

#include "util/error.h"

namespace vkphong::regress {
namespace {

double number(const nlohmann::json& obj, const std::string& key, double fallback, const std::string& at) {
  if (!obj.contains(key)) return fallback;
  if (!obj[key].is_number() || !(obj[key].get<double>() >= 0) || !std::isfinite(obj[key].get<double>()))
    fail(ErrorKind::Input, at + "." + key + ": expected a number >= 0");
  return obj[key].get<double>();
}

}  // namespace

FlipCheck read_flip_check(const nlohmann::json& obj, const std::string& file, const std::string& where,
                          FlipCheck c) {
  const std::string at = file + ": " + where;
  if (!obj.is_object()) fail(ErrorKind::Input, at + ": expected an object");
  static const std::set<std::string> kKeys = {"statistic", "fail", "warn", "ppd", "mode"};
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!kKeys.count(it.key())) fail(ErrorKind::Input, at + "." + it.key() + ": unknown key");
  if (obj.contains("statistic")) {
    if (!obj["statistic"].is_string()) fail(ErrorKind::Input, at + ".statistic: expected mean, median, p99 or max");
    try {
      c.thresholds.statistic = parse_flip_statistic(obj["statistic"].get<std::string>());
    } catch (const Error& e) {
      fail(ErrorKind::Input, at + ".statistic: " + e.what());
    }
  }
  c.thresholds.fail = number(obj, "fail", c.thresholds.fail, at);
  c.thresholds.warn = number(obj, "warn", c.thresholds.warn, at);
  c.settings.ppd = float(number(obj, "ppd", c.settings.ppd, at));
  if (!(c.settings.ppd > 0)) fail(ErrorKind::Input, at + ".ppd: expected a number > 0");
  if (obj.contains("mode")) {
    const std::string mode = obj["mode"].is_string() ? obj["mode"].get<std::string>() : "";
    if (mode != "hdr" && mode != "preview") fail(ErrorKind::Input, at + ".mode: expected \"hdr\" or \"preview\"");
    c.settings.mode = mode == "hdr" ? FlipMode::Hdr : FlipMode::Preview;
  }
  return c;
}

}  // namespace vkphong::regress
