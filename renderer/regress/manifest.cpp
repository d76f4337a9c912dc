#include "regress/manifest.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "util/error.h"
#include "util/json_input.h"

namespace vkphong::regress {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Context {
  std::string file;
  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    fail(ErrorKind::Input, file + ": " + where + ": " + what);
  }
};

void check_keys(const Context& cx, const json& obj, const std::string& where, const std::set<std::string>& allowed) {
  if (!obj.is_object()) cx.bad(where, "expected an object");
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!allowed.count(it.key())) cx.bad(where + "." + it.key(), "unknown key");
}

std::string get_string(const Context& cx, const json& obj, const std::string& key, const std::string& where,
                       const std::string& fallback) {
  if (!obj.contains(key)) return fallback;
  if (!obj[key].is_string()) cx.bad(where + "." + key, "expected a string");
  return obj[key].get<std::string>();
}

bool get_bool(const Context& cx, const json& obj, const std::string& key, const std::string& where, bool fallback) {
  if (!obj.contains(key)) return fallback;
  if (!obj[key].is_boolean()) cx.bad(where + "." + key, "expected true or false");
  return obj[key].get<bool>();
}

double get_threshold(const Context& cx, const json& obj, const std::string& key, const std::string& where,
                     double fallback) {
  if (!obj.contains(key)) return fallback;
  const json& v = obj[key];
  if (v.is_string() && v.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  if (!v.is_number() || v.get<double>() < 0) cx.bad(where + "." + key, "expected a number >= 0 or \"inf\"");
  return v.get<double>();
}

CompareThresholds read_thresholds(const Context& cx, const json& obj, const std::string& where,
                                  CompareThresholds t) {
  check_keys(cx, obj, where,
             {"fail", "fail_percent", "hard_fail", "fail_relative", "allow_failures", "warn", "warn_percent",
              "hard_warn", "warn_relative"});
  t.fail = get_threshold(cx, obj, "fail", where, t.fail);
  t.fail_percent = get_threshold(cx, obj, "fail_percent", where, t.fail_percent);
  t.hard_fail = get_threshold(cx, obj, "hard_fail", where, t.hard_fail);
  t.fail_relative = get_threshold(cx, obj, "fail_relative", where, t.fail_relative);
  t.allow_failures = (long long)get_threshold(cx, obj, "allow_failures", where, double(t.allow_failures));
  t.warn = get_threshold(cx, obj, "warn", where, t.warn);
  t.warn_percent = get_threshold(cx, obj, "warn_percent", where, t.warn_percent);
  t.hard_warn = get_threshold(cx, obj, "hard_warn", where, t.hard_warn);
  t.warn_relative = get_threshold(cx, obj, "warn_relative", where, t.warn_relative);
  return t;
}

std::vector<std::string> get_strings(const Context& cx, const json& obj, const std::string& key,
                                     const std::string& where, std::vector<std::string> fallback) {
  if (!obj.contains(key)) return fallback;
  const json& v = obj[key];
  if (!v.is_array()) cx.bad(where + "." + key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.is_string()) cx.bad(where + "." + key, "expected an array of strings");
    out.push_back(e.get<std::string>());
  }
  return out;
}

void check_size(const Context& cx, const std::string& s, const std::string& where) {
  const auto x = s.find('x');
  auto positive = [](const std::string& n) {
    return !n.empty() && n.size() <= 5 && n.find_first_not_of("0123456789") == std::string::npos && std::stoi(n) > 0;
  };
  if (x == std::string::npos || !positive(s.substr(0, x)) || !positive(s.substr(x + 1)))
    cx.bad(where, "\"" + s + "\": expected WxH, e.g. 160x120");
}

// Options that would name a file regress does not choose (vkphong's output
// options, any subcommand), alone or as "--png=FILE".
void check_options(const Context& cx, const std::vector<std::string>& options, const std::string& where) {
  static const std::set<std::string> kOutputs = {"-o", "--output", "--out", "--png", "--json", "--csv", "--heatmap", "--junit"};
  for (const std::string& o : options) {
    const std::string name = o.rfind("--", 0) == 0 ? o.substr(0, o.find('=')) : o;
    if (kOutputs.count(name))
      cx.bad(where + ".options", "\"" + o + "\" names an output file; regress chooses a case's outputs itself");
  }
}

// "time": seconds, a finite number, kept as the text render --time is given.
std::string get_time(const Context& cx, const json& obj, const std::string& where, const std::string& fallback) {
  if (!obj.contains("time")) return fallback;
  const json& v = obj["time"];
  if (!v.is_number() || !std::isfinite(v.get<double>())) cx.bad(where + ".time", "expected seconds, a finite number");
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v.get<double>());
  return text;
}

double get_timeout(const Context& cx, const json& obj, const std::string& where, double fallback) {
  if (!obj.contains("timeout")) return fallback;
  const json& v = obj["timeout"];
  if (!v.is_number() || !(v.get<double>() > 0) || v.get<double>() > 86400)
    cx.bad(where + ".timeout", "expected seconds, a number > 0 and at most 86400");
  return v.get<double>();
}

std::string resolve(const std::string& dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(dir) / p).lexically_normal().string();
}

// "defaults": any case key but name, scene and golden.
Case read_manifest_defaults(const Context& cx, const json& root, const Manifest& m) {
  Case defaults;
  defaults.size = "160x120";
  if (!root.contains("defaults")) return defaults;
  const json& d = root["defaults"];
  check_keys(cx, d, "defaults",
             {"shading", "specular", "size", "precision", "half", "options", "thresholds", "flip", "channels", "timeout", "mask", "percentile",
              "time", "animation"});
  defaults.shading = get_string(cx, d, "shading", "defaults", "");
  defaults.specular = get_string(cx, d, "specular", "defaults", "");
  defaults.size = get_string(cx, d, "size", "defaults", defaults.size);
  defaults.precision = get_string(cx, d, "precision", "defaults", defaults.precision);
  defaults.half = get_bool(cx, d, "half", "defaults", defaults.half);
  defaults.options = get_strings(cx, d, "options", "defaults", {});
  check_options(cx, defaults.options, "defaults");
  defaults.timeout_seconds = get_timeout(cx, d, "defaults", defaults.timeout_seconds);
  defaults.time = get_time(cx, d, "defaults", defaults.time);
  defaults.animation = get_string(cx, d, "animation", "defaults", defaults.animation);
  defaults.channels = get_strings(cx, d, "channels", "defaults", {});
  if (d.contains("thresholds"))
    defaults.thresholds = read_thresholds(cx, d["thresholds"], "defaults.thresholds", defaults.thresholds);
  if (d.contains("flip")) defaults.flip = read_flip_check(d["flip"], cx.file, "defaults.flip", FlipCheck{});
  if (d.contains("mask")) defaults.mask = read_mask(d["mask"], cx.file, "defaults.mask", m.dir);
  if (d.contains("percentile")) defaults.percentile = read_percentile_check(d["percentile"], cx.file, "defaults.percentile");
  return defaults;
}

// cases[i] over the defaults: every key checked, paths resolved; its name not one of `names` (then added).
Case read_manifest_case(const Context& cx, const json& c, const std::string& where, const Case& defaults,
                        const Manifest& m, std::set<std::string>& names) {
  check_keys(cx, c, where,
             {"name", "scene", "shading", "specular", "size", "precision", "half", "options", "golden",
              "thresholds", "flip", "channels", "comment", "timeout", "mask", "percentile",
              "time", "animation"});
  Case k = defaults;
  k.name = get_string(cx, c, "name", where, "");
  if (k.name.empty() || k.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") !=
                            std::string::npos || k.name[0] == '.')
    cx.bad(where + ".name", "expected a name of letters, digits, '.', '_' and '-' (not starting with '.')");
  if (!names.insert(k.name).second) cx.bad(where + ".name", "\"" + k.name + "\" is used twice");
  k.scene_as_written = get_string(cx, c, "scene", where, "");
  if (k.scene_as_written.empty()) cx.bad(where + ".scene", "missing");
  if (k.scene_as_written[0] == '-')
    cx.bad(where + ".scene", "\"" + k.scene_as_written + "\" starts with '-' (it would read as an option); write ./" +
                                 k.scene_as_written);
  k.scene = resolve(m.dir, k.scene_as_written);
  for (const auto& [var, dir] : {std::pair{"${assets}/", &m.assets_dir}, std::pair{"${assets_next}/", &m.assets_next_dir}}) {
    const std::string prefix = var;
    if (k.scene_as_written.rfind(prefix, 0) != 0) continue;
    k.uses_assets = true;
    std::string rest = k.scene_as_written.substr(prefix.size());
    while (!rest.empty() && rest[0] == '/') rest.erase(0, 1);
    k.scene = (fs::path(*dir) / rest).lexically_normal().string();
  }
  k.shading = get_string(cx, c, "shading", where, k.shading);
  if (!k.shading.empty() && !parse_shading_model(k.shading))
    cx.bad(where + ".shading", "\"" + k.shading + "\": expected one of " + std::string(shading_model_names()));
  k.specular = get_string(cx, c, "specular", where, k.specular);
  if (!k.specular.empty() && !parse_specular_model(k.specular))
    cx.bad(where + ".specular", "\"" + k.specular + "\": expected phong or blinn");
  k.size = get_string(cx, c, "size", where, k.size);
  check_size(cx, k.size, where + ".size");
  k.precision = get_string(cx, c, "precision", where, k.precision);
  if (!k.precision.empty() && !parse_precision(k.precision))
    cx.bad(where + ".precision", "\"" + k.precision + "\": expected fp16, fp32 or fp64");
  k.half = get_bool(cx, c, "half", where, k.half);
  k.options = get_strings(cx, c, "options", where, k.options);
  check_options(cx, k.options, where + " (\"" + k.name + "\")");
  k.timeout_seconds = get_timeout(cx, c, where, k.timeout_seconds);
  k.time = get_time(cx, c, where, k.time);
  k.animation = get_string(cx, c, "animation", where, k.animation);
  k.channels = get_strings(cx, c, "channels", where, k.channels);
  k.golden_as_written = get_string(cx, c, "golden", where, k.name + ".exr");
  k.golden = resolve(m.dir, k.golden_as_written);
  if (c.contains("thresholds")) k.thresholds = read_thresholds(cx, c["thresholds"], where + ".thresholds", k.thresholds);
  if (c.contains("flip")) k.flip = read_flip_check(c["flip"], cx.file, where + ".flip", k.flip.value_or(FlipCheck{}));
  if (c.contains("percentile")) k.percentile = read_percentile_check(c["percentile"], cx.file, where + ".percentile");
  if (c.contains("mask")) k.mask = read_mask(c["mask"], cx.file, where + ".mask", m.dir);  // replaces the default
  return k;
}

}  // namespace

Manifest load_manifest(const std::string& path) {
  Context cx{path};
  // A regular file only (a FIFO or a folder is one line, not a hang or
  // "unexpected end of input"), bounded in size and nesting.
  const json root = read_json_file(path, "manifest " + path, JsonLimits{}, ErrorKind::Input);
  check_keys(cx, root, "manifest", {"vkphong_regress", "assets", "assets_next", "golden_device", "defaults", "cases", "comment"});
  if (!root.contains("vkphong_regress") || root["vkphong_regress"] != 1)
    cx.bad("vkphong_regress", "expected 1 (the manifest format version)");

  Manifest m;
  m.path = path;
  m.dir = fs::path(path).parent_path().string();
  if (m.dir.empty()) m.dir = ".";
  // Each asset folder: its environment variable wins over the manifest's key.
  const auto asset_root = [&](const char* env_name, const char* key, const char* fallback) {
    const char* env = std::getenv(env_name);
    if (env && *env) return std::string(env);
    return resolve(m.dir, get_string(cx, root, key, "manifest", fallback));
  };
  m.assets_dir = asset_root("VKPHONG_ASSETS", "assets", "assets");
  m.assets_next_dir = asset_root("VKPHONG_ASSETS_NEXT", "assets_next", "assets-next");

  m.golden_device = get_string(cx, root, "golden_device", "manifest", "");
  if (!m.golden_device.empty() && device_slug(m.golden_device) != m.golden_device)
    cx.bad("golden_device", "\"" + m.golden_device + "\": expected a driver name as regress writes it (e.g. llvmpipe)");

  const Case defaults = read_manifest_defaults(cx, root, m);
  if (!root.contains("cases") || !root["cases"].is_array()) cx.bad("cases", "expected an array of cases");
  std::set<std::string> names;
  for (size_t i = 0; i < root["cases"].size(); ++i) {
    const std::string where = "cases[" + std::to_string(i) + "]";
    m.cases.push_back(read_manifest_case(cx, root["cases"][i], where, defaults, m, names));
  }
  return m;
}

std::vector<size_t> shard_cases(size_t case_count, int index, int count) {
  if (count < 1 || index < 0 || index >= count)
    fail(ErrorKind::Usage, "shard " + std::to_string(index) + "/" + std::to_string(count) +
                               ": expected 0 <= index < count");
  std::vector<size_t> out;
  for (size_t i = size_t(index); i < case_count; i += size_t(count)) out.push_back(i);
  return out;
}

}  // namespace vkphong::regress
