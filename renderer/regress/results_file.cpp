#include "regress/results_file.h"

#include <algorithm>
#include <array>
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
constexpr int kResultsFormat = 1;  // "vkphong_regress_results"

// The text fields, one row each: written and read back by the same rows.
struct CaseText {
  const char* key;
  std::string Case::*value;
};
constexpr std::array<CaseText, 6> kCaseTexts = {{{"scene", &Case::scene_as_written},
                                                 {"shading", &Case::shading},
                                                 {"specular", &Case::specular},
                                                 {"size", &Case::size},
                                                 {"precision", &Case::precision},
                                                 {"golden", &Case::golden_as_written}}};
struct ResultFile {
  const char* key;
  std::string CaseResult::*value;
};
constexpr std::array<ResultFile, 5> kResultFiles = {{{"new_exr", &CaseResult::new_exr},
                                                     {"new_png", &CaseResult::new_png},
                                                     {"golden_png", &CaseResult::golden_png},
                                                     {"heatmap_png", &CaseResult::heatmap_png},
                                                     {"render_log", &CaseResult::render_log}}};
struct DeviceText {
  const char* key;
  std::string DeviceKey::*value;
};
constexpr std::array<DeviceText, 5> kDeviceTexts = {{{"driver", &DeviceKey::driver},
                                                     {"version", &DeviceKey::version},
                                                     {"name", &DeviceKey::device_name},
                                                     {"source", &DeviceKey::source},
                                                     {"note", &DeviceKey::note}}};
struct ChoiceText {
  const char* key;
  std::string GoldenChoice::*value;
};
constexpr std::array<ChoiceText, 4> kChoiceTexts = {{{"device", &GoldenChoice::device},
                                                     {"plain", &GoldenChoice::plain},
                                                     {"plain_as_written", &GoldenChoice::plain_as_written},
                                                     {"why", &GoldenChoice::why}}};

json device_json(const DeviceKey& d) {
  json j = {{"key", d.text()}, {"driver_id", d.driver_id}};
  for (const auto& f : kDeviceTexts) j[f.key] = d.*f.value;
  return j;
}

json golden_choice_json(const GoldenChoice& g) {
  json j = {{"level", to_string(g.level)}};
  for (const auto& f : kChoiceTexts) j[f.key] = g.*f.value;
  return j;
}

// The case's checks beside idiff's, in the manifest's own shapes (read back by its readers).
void checks_json(const Case& c, json& k) {
  if (c.flip)
    k["flip"] = {{"statistic", to_string(c.flip->thresholds.statistic)}, {"fail", c.flip->thresholds.fail},
                 {"warn", c.flip->thresholds.warn},                      {"ppd", c.flip->settings.ppd},
                 {"mode", to_string(c.flip->settings.mode)}};
  if (c.percentile) {
    k["percentile"] = {{"p", c.percentile->p}, {"max", c.percentile->max}};
    if (c.percentile->warn >= 0) k["percentile"]["warn"] = c.percentile->warn;
  }
  if (!c.mask.empty()) {
    k["mask"] = {{"rects", c.mask.rects}};
    if (!c.mask.image.empty()) k["mask"]["image"] = c.mask.image_as_written;
  }
}

json case_json(const CaseResult& r) {
  const Case& c = *r.c;
  json j = {{"name", c.name},        {"outcome", to_string(r.outcome)},  {"message", r.message},
            {"golden", c.golden},    {"seconds", r.seconds},             {"render_seconds", r.render_seconds},
            {"suite", r.suite},      {"heatmap_scale", finite_or_null(r.heatmap_scale)},
            {"golden_choice", golden_choice_json(c.golden_choice)}};
  if (!r.was.empty()) j["was"] = r.was;
  if (r.compare) j["figures"] = diff_json(*r.compare, c.thresholds, c.golden, r.new_exr);
  if (r.flip && c.flip) j["flip"] = flip_json(*r.flip, c.flip->thresholds);
  json k = {{"half", c.half}, {"options", c.options}, {"thresholds", thresholds_json(c.thresholds)}};
  for (const auto& f : kCaseTexts) k[f.key] = c.*f.value;
  checks_json(c, k);
  j["case"] = k;
  json files;
  for (const auto& f : kResultFiles) files[f.key] = r.*f.value;
  j["files"] = files;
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
  long long count(const json& obj, const std::string& key, const std::string& where, bool optional = false) const {
    if (optional && (!obj.is_object() || !obj.contains(key))) return 0;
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
  // `s` as one of `values` (by to_string), else an error listing them.
  template <class E, size_t N>
  E one_of(const std::string& s, const std::array<E, N>& values, const std::string& where) const {
    std::string names;
    for (E v : values) {
      if (s == to_string(v)) return v;
      names += (names.empty() ? "" : ", ") + std::string(to_string(v));
    }
    bad(where, "\"" + s + "\": expected one of " + names);
  }
  // A manifest reader's error (Input, "file: where: ...") as this file's (Usage).
  template <class F>
  auto as_usage(F&& read) const {
    try {
      return read();
    } catch (const Error& e) {
      throw Error(ErrorKind::Usage, e.what());
    }
  }
};

constexpr std::array<Verdict, 3> kVerdicts = {Verdict::Pass, Verdict::Warn, Verdict::Fail};
constexpr std::array<Outcome, 7> kOutcomes = {Outcome::Error,   Outcome::Missing, Outcome::Fail,   Outcome::Updated,
                                              Outcome::Warn,    Outcome::Pass,    Outcome::Skipped};
constexpr std::array<GoldenLevel, 4> kGoldenLevels = {GoldenLevel::Version, GoldenLevel::Driver, GoldenLevel::Plain,
                                                      GoldenLevel::None};
constexpr std::array<FlipMode, 3> kFlipModes = {FlipMode::Hdr, FlipMode::Preview, FlipMode::Display};

CompareThresholds read_thresholds(const Reader& rd, const json& t, const std::string& w) {
  CompareThresholds out;
  for (const auto& f : kThresholdNumbers) out.*f.value = rd.number(t, f.key, w);
  out.allow_failures = rd.count(t, "allow_failures", w);
  return out;
}

CompareResult read_figures(const Reader& rd, const json& f, const std::string& w) {
  CompareResult r;
  r.width = int(rd.count(f, "width", w));
  r.height = int(rd.count(f, "height", w));
  r.channels = rd.texts(f, "channels", w);
  for (const auto& n : kFigureNumbers) r.*n.value = rd.number(f, n.key, w);
  for (const auto& n : kFigureCounts) r.*n.value = size_t(rd.count(f, n.key, w));
  const json& max = rd.at(f, "max_pixel", w);
  r.max_x = int(rd.count(max, "x", w + ".max_pixel"));
  r.max_y = int(rd.count(max, "y", w + ".max_pixel"));
  r.max_channel = rd.text(max, "channel", w + ".max_pixel");
  r.verdict = rd.one_of(rd.text(f, "verdict", w), kVerdicts, w + ".verdict");
  return r;
}

// A result's "flip" (flip_json's shape): the statistics, the value and verdict, the settings.
FlipComparison read_flip(const Reader& rd, const json& f, const std::string& w) {
  FlipComparison r;
  r.stats = {rd.number(f, "mean", w), rd.number(f, "median", w), rd.number(f, "max", w), rd.number(f, "p99", w)};
  r.value = rd.number(f, "value", w);
  r.verdict = rd.one_of(rd.text(f, "verdict", w), kVerdicts, w + ".verdict");
  r.settings.mode = rd.one_of(rd.text(f, "mode", w), kFlipModes, w + ".mode");
  r.settings.ppd = float(rd.number(f, "ppd", w));
  r.settings.exposure_ev = rd.number(f, "exposure_ev", w, true);
  if (f.contains("exposures")) {
    const json& e = f["exposures"];
    const std::string we = w + ".exposures";
    r.exposures = {float(rd.number(e, "start", we)), float(rd.number(e, "stop", we)), int(rd.count(e, "count", we)),
                   rd.flag(e, "median_of_nonblack", we)};
  }
  return r;
}

void read_checks(const Reader& rd, const json& k, const std::string& w, Case& c) {
  if (k.contains("flip"))
    c.flip = rd.as_usage([&] { return read_flip_check(k["flip"], rd.file, w + ".flip", FlipCheck{}); });
  if (k.contains("percentile"))
    c.percentile = rd.as_usage([&] { return read_percentile_check(k["percentile"], rd.file, w + ".percentile"); });
  if (k.contains("mask")) c.mask = rd.as_usage([&] { return read_mask(k["mask"], rd.file, w + ".mask", "."); });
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
  for (const auto& f : kCaseTexts) c.*f.value = rd.text(k, f.key, wk);
  c.half = rd.flag(k, "half", wk);
  c.options = rd.texts(k, "options", wk);
  c.thresholds = read_thresholds(rd, rd.at(k, "thresholds", wk), wk + ".thresholds");
  read_checks(rd, k, wk, c);
  if (e.contains("golden_choice")) {  // absent in a results.json from before goldens per device
    const json& g = e["golden_choice"];
    const std::string wg = w + ".golden_choice";
    for (const auto& f : kChoiceTexts) c.golden_choice.*f.value = rd.text(g, f.key, wg);
    c.golden_choice.level = rd.one_of(rd.text(g, "level", wg), kGoldenLevels, wg + ".level");
  }
  return c;
}

CaseResult read_result(const Reader& rd, const json& e, const std::string& w, const Case& c, size_t suites) {
  CaseResult r;
  r.c = &c;
  r.outcome = rd.one_of(rd.text(e, "outcome", w), kOutcomes, w + ".outcome");
  r.message = rd.text(e, "message", w);
  r.was = rd.text(e, "was", w, true);
  r.seconds = rd.number(e, "seconds", w);
  r.render_seconds = rd.number(e, "render_seconds", w);
  r.suite = size_t(rd.count(e, "suite", w, true));
  if (r.suite >= suites) rd.bad(w + ".suite", "expected an index of \"suites\"");
  if (e.contains("figures")) r.compare = read_figures(rd, e["figures"], w + ".figures");
  if (e.contains("flip")) r.flip = read_flip(rd, e["flip"], w + ".flip");
  const json& f = rd.at(e, "files", w);
  for (const auto& file : kResultFiles) r.*file.value = rd.text(f, file.key, w + ".files");
  r.heatmap_scale = rd.number(e, "heatmap_scale", w);
  return r;
}

DeviceKey read_device(const Reader& rd, const json& root) {
  DeviceKey d;
  if (!root.contains("device")) return d;
  const json& j = root["device"];
  for (const auto& f : kDeviceTexts) d.*f.value = rd.text(j, f.key, "device");
  d.driver_id = int(rd.count(j, "driver_id", "device"));
  return d;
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
  info.device = read_device(rd, root);
  info.merged_shards = size_t(rd.count(root, "merged_shards", "results", true));
  if (root.contains("suites")) {
    const json& suites = root["suites"];
    if (!suites.is_array()) rd.bad("suites", "expected an array");
    for (size_t i = 0; i < suites.size(); ++i) {
      const std::string w = "suites[" + std::to_string(i) + "]";
      info.suites.push_back({rd.text(suites[i], "name", w), rd.number(suites[i], "seconds", w)});
    }
  }
  return info;
}

}  // namespace

nlohmann::json results_document(const RunInfo& run, const std::vector<CaseResult>& results) {
  json cases = json::array();
  for (const auto& r : results) cases.push_back(case_json(r));
  json suites = json::array();
  for (const SuiteInfo& s : run.suites) suites.push_back({{"name", s.name}, {"seconds", s.seconds}});
  if (run.suites.empty()) suites.push_back({{"name", run.suite}, {"seconds", run.seconds}});
  json j = {{"vkphong_regress_results", kResultsFormat},
            {"manifest", run.manifest},
            {"manifest_cases", run.manifest_cases},
            {"shard", {{"index", run.shard_index}, {"count", run.shard_count}}},
            {"filtered", run.filtered},
            {"suite", run.suite},
            {"suites", suites},
            {"merged_shards", run.merged_shards},
            {"seconds", run.seconds},
            {"device", device_json(run.device)},
            {"cases", cases}};
  return utf8_json(j);  // a path or message that is not UTF-8 cannot fail the run
}

LoadedRun read_results(const nlohmann::json& root, const std::string& label) {
  const Reader rd{label};
  if (root.is_array()) rd.bad("results", "an array: written by an older vkphong (rerun the shard)");
  if (!root.is_object() || !root.contains("vkphong_regress_results") || root["vkphong_regress_results"] != kResultsFormat)
    rd.bad("vkphong_regress_results", "expected 1 (not a vkphong regress results.json?)");
  LoadedRun run;
  run.info = read_info(rd, root);
  const size_t suites = std::max<size_t>(1, run.info.suites.size());
  const json& cases = rd.at(root, "cases", "results");
  if (!cases.is_array()) rd.bad("cases", "expected an array");
  for (size_t i = 0; i < cases.size(); ++i) run.cases.push_back(read_case(rd, cases[i], "cases[" + std::to_string(i) + "]"));
  for (size_t i = 0; i < cases.size(); ++i)
    run.results.push_back(read_result(rd, cases[i], "cases[" + std::to_string(i) + "]", run.cases[i], suites));
  return run;
}

LoadedRun load_results(const std::string& path) {
  return read_results(read_json_file(path, path, JsonLimits{}, ErrorKind::Usage), path);
}

}  // namespace vkphong::regress
