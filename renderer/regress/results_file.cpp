#include "regress/results_file.h"

#include <cmath>
#include <limits>

#include "regress/figures.h"
#include "regress/flip_figures.h"
#include "util/error.h"
#include "util/json_input.h"
#include "util/utf8.h"

namespace vkphong::regress {
namespace {

using nlohmann::json;
constexpr int kFormat = 1;  // "vkphong_regress_results"

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json thresholds_json(const CompareThresholds& t) {
  return {{"fail", finite_or_null(t.fail)},           {"fail_relative", t.fail_relative},
          {"fail_percent", t.fail_percent},           {"hard_fail", finite_or_null(t.hard_fail)},
          {"allow_failures", t.allow_failures},       {"warn", finite_or_null(t.warn)},
          {"warn_relative", t.warn_relative},         {"warn_percent", t.warn_percent},
          {"hard_warn", finite_or_null(t.hard_warn)}};
}

json case_json(const CaseResult& r) {
  const Case& c = *r.c;
  json j;
  j["name"] = c.name;
  j["outcome"] = to_string(r.outcome);
  j["message"] = r.message;
  if (!r.was.empty()) j["was"] = r.was;
  j["golden"] = c.golden;
  j["seconds"] = r.seconds;
  j["render_seconds"] = r.render_seconds;
  if (r.compare) j["figures"] = diff_json(*r.compare, c.thresholds, c.golden, r.new_exr);
  if (r.flip && c.flip) j["flip"] = flip_json(*r.flip, c.flip->thresholds);  // written for readers; --merge does not need it
  j["case"] = {{"scene", c.scene_as_written}, {"shading", c.shading},   {"specular", c.specular},
               {"size", c.size},              {"precision", c.precision}, {"half", c.half},
               {"options", c.options},        {"golden", c.golden_as_written},
               {"thresholds", thresholds_json(c.thresholds)}};
  j["files"] = {{"new_exr", r.new_exr},         {"new_png", r.new_png},         {"golden_png", r.golden_png},
                {"heatmap_png", r.heatmap_png}, {"render_log", r.render_log}};
  j["heatmap_scale"] = finite_or_null(r.heatmap_scale);
  return j;
}

// Reading, with every key checked: one line naming the file and the key.
struct Reader {
  std::string file;
  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    fail(ErrorKind::Usage, file + ": " + where + ": " + what);
  }
  const json& at(const json& obj, const std::string& key, const std::string& where) const {
    if (!obj.is_object()) bad(where, "expected an object");
    if (!obj.contains(key)) bad(where + "." + key, "missing");
    return obj[key];
  }
  std::string text(const json& obj, const std::string& key, const std::string& where, bool optional = false) const {
    if (optional && (!obj.is_object() || !obj.contains(key))) return "";
    const json& v = at(obj, key, where);
    if (!v.is_string()) bad(where + "." + key, "expected a string");
    return v.get<std::string>();
  }
  // A number; null is infinity (how the writer stores it).
  double number(const json& obj, const std::string& key, const std::string& where, bool optional = false) const {
    if (optional && (!obj.is_object() || !obj.contains(key))) return 0;
    const json& v = at(obj, key, where);
    if (v.is_null()) return std::numeric_limits<double>::infinity();
    if (!v.is_number()) bad(where + "." + key, "expected a number");
    return v.get<double>();
  }
  long long count(const json& obj, const std::string& key, const std::string& where) const {
    const double v = number(obj, key, where);
    if (!(v >= 0 && v <= 9.0e15) || v != std::floor(v)) bad(where + "." + key, "expected a count");
    return (long long)v;
  }
  bool flag(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = at(obj, key, where);
    if (!v.is_boolean()) bad(where + "." + key, "expected true or false");
    return v.get<bool>();
  }
  std::vector<std::string> texts(const json& obj, const std::string& key, const std::string& where) const {
    const json& v = at(obj, key, where);
    if (!v.is_array()) bad(where + "." + key, "expected an array of strings");
    std::vector<std::string> out;
    for (const auto& e : v) {
      if (!e.is_string()) bad(where + "." + key, "expected an array of strings");
      out.push_back(e.get<std::string>());
    }
    return out;
  }
};

CompareThresholds read_thresholds(const Reader& rd, const json& t, const std::string& w) {
  CompareThresholds out;
  out.fail = rd.number(t, "fail", w);
  out.fail_relative = rd.number(t, "fail_relative", w);
  out.fail_percent = rd.number(t, "fail_percent", w);
  out.hard_fail = rd.number(t, "hard_fail", w);
  out.allow_failures = rd.count(t, "allow_failures", w);
  out.warn = rd.number(t, "warn", w);
  out.warn_relative = rd.number(t, "warn_relative", w);
  out.warn_percent = rd.number(t, "warn_percent", w);
  out.hard_warn = rd.number(t, "hard_warn", w);
  return out;
}

CompareResult read_figures(const Reader& rd, const json& f, const std::string& w) {
  CompareResult r;
  r.width = int(rd.count(f, "width", w));
  r.height = int(rd.count(f, "height", w));
  r.channels = rd.texts(f, "channels", w);
  r.mean_error = rd.number(f, "mean_error", w);
  r.rms_error = rd.number(f, "rms_error", w);
  r.psnr = rd.number(f, "psnr", w);
  r.peak = rd.number(f, "peak", w);
  r.max_error = rd.number(f, "max_error", w);
  const json& max = rd.at(f, "max_pixel", w);
  r.max_x = int(rd.count(max, "x", w + ".max_pixel"));
  r.max_y = int(rd.count(max, "y", w + ".max_pixel"));
  r.max_channel = rd.text(max, "channel", w + ".max_pixel");
  r.mean_relative_error = rd.number(f, "mean_relative_error", w);
  r.max_relative_error = rd.number(f, "max_relative_error", w);
  r.nonfinite_mismatches = size_t(rd.count(f, "nonfinite_mismatches", w));
  r.pixels = size_t(rd.count(f, "pixels", w));
  r.warn_pixels = size_t(rd.count(f, "warn_pixels", w));
  r.warn_pixel_percent = rd.number(f, "warn_pixel_percent", w);
  r.fail_pixels = size_t(rd.count(f, "fail_pixels", w));
  r.fail_pixel_percent = rd.number(f, "fail_pixel_percent", w);
  const std::string verdict = rd.text(f, "verdict", w);
  if (verdict == to_string(Verdict::Pass)) r.verdict = Verdict::Pass;
  else if (verdict == to_string(Verdict::Warn)) r.verdict = Verdict::Warn;
  else if (verdict == to_string(Verdict::Fail)) r.verdict = Verdict::Fail;
  else rd.bad(w + ".verdict", "\"" + verdict + "\": not a verdict");
  return r;
}

Outcome read_outcome(const Reader& rd, const json& e, const std::string& w) {
  const std::string s = rd.text(e, "outcome", w);
  for (Outcome o : {Outcome::Error, Outcome::Missing, Outcome::Fail, Outcome::Updated, Outcome::Warn, Outcome::Pass,
                    Outcome::Skipped})
    if (s == to_string(o)) return o;
  rd.bad(w + ".outcome", "\"" + s + "\": expected error, missing, fail, updated, warn, pass or skipped");
}

Case read_case(const Reader& rd, const json& e, const std::string& w) {
  Case c;
  c.name = rd.text(e, "name", w);
  if (c.name.empty() || c.name[0] == '.' ||
      c.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") != std::string::npos)
    rd.bad(w + ".name", "expected a case name (letters, digits, '.', '_', '-')");
  c.golden = rd.text(e, "golden", w);
  const json& k = rd.at(e, "case", w);
  const std::string wk = w + ".case";
  c.scene_as_written = rd.text(k, "scene", wk);
  c.shading = rd.text(k, "shading", wk);
  c.specular = rd.text(k, "specular", wk);
  c.size = rd.text(k, "size", wk);
  c.precision = rd.text(k, "precision", wk);
  c.half = rd.flag(k, "half", wk);
  c.options = rd.texts(k, "options", wk);
  c.golden_as_written = rd.text(k, "golden", wk);
  c.thresholds = read_thresholds(rd, rd.at(k, "thresholds", wk), wk + ".thresholds");
  return c;
}

CaseResult read_result(const Reader& rd, const json& e, const std::string& w, const Case& c) {
  CaseResult r;
  r.c = &c;
  r.outcome = read_outcome(rd, e, w);
  r.message = rd.text(e, "message", w);
  r.was = rd.text(e, "was", w, true);
  r.seconds = rd.number(e, "seconds", w);
  r.render_seconds = rd.number(e, "render_seconds", w);
  if (e.contains("figures")) r.compare = read_figures(rd, e["figures"], w + ".figures");
  const json& f = rd.at(e, "files", w);
  const std::string wf = w + ".files";
  r.new_exr = rd.text(f, "new_exr", wf);
  r.new_png = rd.text(f, "new_png", wf);
  r.golden_png = rd.text(f, "golden_png", wf);
  r.heatmap_png = rd.text(f, "heatmap_png", wf);
  r.render_log = rd.text(f, "render_log", wf);
  r.heatmap_scale = rd.number(e, "heatmap_scale", w);
  return r;
}

RunInfo read_info(const Reader& rd, const json& root) {
  RunInfo info;
  info.manifest = rd.text(root, "manifest", "results");
  info.manifest_cases = size_t(rd.count(root, "manifest_cases", "results"));
  const json& shard = rd.at(root, "shard", "results");
  info.shard_index = int(rd.count(shard, "index", "shard"));
  info.shard_count = int(rd.count(shard, "count", "shard"));
  if (info.shard_count < 1 || info.shard_index >= info.shard_count || info.shard_count > 1000000)
    rd.bad("shard", "expected 0 <= index < count");
  info.filtered = rd.flag(root, "filtered", "results");
  info.suite = rd.text(root, "suite", "results");
  info.seconds = rd.number(root, "seconds", "results");
  return info;
}

}  // namespace

nlohmann::json results_document(const RunInfo& run, const std::vector<CaseResult>& results) {
  json cases = json::array();
  for (const auto& r : results) cases.push_back(case_json(r));
  json j = {{"vkphong_regress_results", kFormat},
            {"manifest", run.manifest},
            {"manifest_cases", run.manifest_cases},
            {"shard", {{"index", run.shard_index}, {"count", run.shard_count}}},
            {"filtered", run.filtered},
            {"suite", run.suite},
            {"seconds", run.seconds},
            {"cases", cases}};
  return utf8_json(j);  // a path or message that is not UTF-8 cannot fail the run
}

LoadedRun load_results(const std::string& path) {
  const json root = read_json_file(path, path, JsonLimits{}, ErrorKind::Usage);
  const Reader rd{path};
  if (root.is_array()) rd.bad("results", "an array: written by an older vkphong (rerun the shard)");
  if (!root.is_object() || !root.contains("vkphong_regress_results") || root["vkphong_regress_results"] != kFormat)
    rd.bad("vkphong_regress_results", "expected 1 (not a vkphong regress results.json?)");
  LoadedRun run;
  run.info = read_info(rd, root);
  const json& cases = rd.at(root, "cases", "results");
  if (!cases.is_array()) rd.bad("cases", "expected an array");
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string w = "cases[" + std::to_string(i) + "]";
    run.cases.push_back(read_case(rd, cases[i], w));
  }
  for (size_t i = 0; i < cases.size(); ++i)
    run.results.push_back(read_result(rd, cases[i], "cases[" + std::to_string(i) + "]", run.cases[i]));
  return run;
}

}  // namespace vkphong::regress
