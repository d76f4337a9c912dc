// vkphong diff A.exr B.exr: idiff's figures and verdict, exit 0 (within
// tolerance), 1 (not), 2 (cannot compare: unreadable file, different sizes or
// channels, bad options). Every error, of any kind, is mapped to 2 here, so a
// CI script can tell "the images differ" (1) from "the check is broken" (2).
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "regress/figures.h"
#include "image/atomic_file.h"
#include "image/compare.h"
#include "image/exr.h"
#include "image/flip_color.h"
#include "image/flip_compare.h"
#include "image/flip_heatmap.h"
#include "image/heatmap.h"
#include "regress/flip_figures.h"
#include "scene/gltf_file_access.h"
#include "scene/image_decode.h"
#include "util/error.h"
#include "util/parse.h"
#include "util/utf8.h"

namespace vkphong::cli {
using namespace vkphong::regress;

namespace {

// A value option also spelt idiff's way ("--fail-percent" and "-failpercent").
Option idiff_valued(const char* name, const char* idiff_name, const char* value, const char* help) {
  Option o = valued({name}, value, Completes::Text, help);
  o.hidden_names = {idiff_name};
  return o;
}

}  // namespace

// Over 60 lines on purpose: the command's option table, data, a row per option
// (as long as its --help).
const CommandLine& diff_command_line() {
  static const CommandLine command{
      "diff",
      "usage: vkphong diff A.exr B.exr [options]\n"
      "       vkphong diff A B --metric flip [options]   (A, B: EXR or PNG)\n"
      "\n"
      "Compares two EXR images as OpenImageIO's idiff does and prints the mean,\n"
      "RMS, PSNR, max (with its pixel), relative error and the share of pixels\n"
      "over the thresholds. Exit 0: within tolerance (PASS or WARNING), 1: not\n"
      "(FAILURE), 2: cannot compare (unreadable file, different size or channels,\n"
      "bad option). A value fails when |a-b| > fail and |a-b| > relative*(|a|+|b|)/2.\n"
      "\n"
      "options (idiff's spelling, e.g. -failpercent, is accepted too):\n",
      24,
      {
          idiff_valued("--fail", "-fail", "T", "failure threshold on |a-b| (default 1e-6)"),
          idiff_valued("--fail-percent", "-failpercent", "P", "allowed percentage of failing pixels (default 0)"),
          idiff_valued("--hard-fail", "-hardfail", "T", "fail if any value differs by more (default inf)"),
          idiff_valued("--fail-relative", "-failrelative", "R", "relative failure threshold (default 0)"),
          idiff_valued("--allow-failures", "-allowfailures", "N", "failing pixels allowed by count (default 0)"),
          idiff_valued("--warn", "-warn", "T", ""),
          idiff_valued("--warn-percent", "-warnpercent", "P", ""),
          idiff_valued("--hard-warn", "-hardwarn", "T", ""),
          idiff_valued("--warn-relative", "-warnrelative", "R", "the same for warnings (default 1e-6, 0, inf, 0)"),
          valued({"--relative"}, "R", Completes::Text, "--fail-relative R and --warn-relative R"),
          valued({"--channels"}, "LIST", Completes::Text,
                 "compare only these, e.g. R,G,B (default: all, which\n"
                 "must be the same names in both files)"),
          valued({"--json"}, "FILE", Completes::Files, "the figures as JSON (FILE '-': stdout, no text report)"),
          valued({"--heatmap"}, "OUT.png", Completes::Files, "the per-pixel max error as a colour map with a legend"),
          valued({"--heatmap-max"}, "E", Completes::Text,
                 "the error at the top of the heatmap's scale\n"
                 "(default: the largest error)"),
          choice({"--metric"}, "M", {"idiff", "flip"},
                 "idiff (default) or flip: FLIP of B against A as the\n"
                 "reference (Andersson et al. 2020, 2021), whose\n"
                 "verdict decides the exit code; the JSON gains\n"
                 "\"flip\": {mean, median, max, p99, verdict, ...}"),
          choice({"--flip-mode"}, "MODE", {"hdr", "preview"},
                 "hdr: HDR-FLIP of linear EXRs (default for EXRs);\n"
                 "preview: LDR-FLIP of the EXRs as render's PNG\n"
                 "preview shows them (--exposure EV); PNGs: always LDR"),
          valued({"--exposure"}, "EV", Completes::Text, "the preview's exposure for --flip-mode preview (default 0)"),
          choice({"--tonemap"}, "CURVE", {"neutral", "clamp"},
                 "the preview's tone curve for --flip-mode preview:\n"
                 "neutral (default, as render's PNG) or clamp"),
          valued({"--ppd"}, "P", Completes::Text,
                 "pixels per degree of the viewing setup (default 67.02:\n"
                 "0.7 m from a 0.7 m wide monitor of 3840 pixels)"),
          choice({"--flip-statistic"}, "S", {"mean", "median", "p99", "max"},
                 "mean (default), median, p99 or max: the one thresholded"),
          valued({"--flip-fail"}, "T", Completes::Text, ""),
          valued({"--flip-warn"}, "T", Completes::Text,
                 "fail / warn when it exceeds T (default 0.05, 0.02)\n"
                 "(with --metric flip, --heatmap writes the FLIP map in\n"
                 "magma, 0 black to 1 pale yellow)"),
          flag({"-q", "--quiet"}, "print only the verdict line"),
          help_row(),
      },
      "exr|png"};
  return command;
}

namespace {

double threshold(const Args& args, const std::string& name, const std::string& alias, double fallback) {
  auto v = name == alias ? args.value(name) : args.value(name, alias);
  if (!v) return fallback;
  const auto d = parse_real(*v);
  if (!d || std::isnan(*d) || *d < 0) fail(ErrorKind::Usage, name + " " + *v + ": expected a number >= 0 (or inf)");
  return *d;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  if (out.empty()) fail(ErrorKind::Usage, "--channels " + s + ": expected a list such as R,G,B");
  return out;
}

bool is_png(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".png") == 0 || path.compare(path.size() - 4, 4, ".PNG") == 0);
}

// A PNG as linear R, G, B (its sRGB codes decoded): what a viewer shows.
Image read_png_linear(const std::string& path) {
  const uint64_t size = regular_file_size(path, path);
  if (size > (uint64_t(1) << 31)) fail(ErrorKind::Input, path + ": too large for a PNG to compare");
  const std::vector<unsigned char> bytes = read_file_prefix(path, size, path);
  DecodedImage d;
  try {
    d = decode_image_bytes(bytes.data(), bytes.size(), uint64_t(1) << 28);
  } catch (const Error& e) {
    throw Error(ErrorKind::Input, path + ": " + e.what());
  }
  Image im;
  im.width = d.width;
  im.height = d.height;
  im.channels = {"R", "G", "B"};
  im.pixels.resize(size_t(d.width) * size_t(d.height) * 3);
  for (size_t p = 0; p < size_t(d.width) * size_t(d.height); ++p)
    for (int c = 0; c < 3; ++c) im.pixels[p * 3 + c] = flip::srgb_to_linear(float(d.rgba[p * 4 + c]) / 255.0f);
  return im;
}

FlipSettings flip_settings(const Args& args, bool png_inputs) {
  FlipSettings s;
  const std::string mode = args.value("--flip-mode").value_or("hdr");
  if (mode != "hdr" && mode != "preview") fail(ErrorKind::Usage, "--flip-mode " + mode + ": expected hdr or preview");
  s.mode = png_inputs ? FlipMode::Display : mode == "preview" ? FlipMode::Preview : FlipMode::Hdr;
  if (auto ev = args.value("--exposure")) {
    const auto d = parse_real(*ev);
    if (!d || !std::isfinite(*d)) fail(ErrorKind::Usage, "--exposure " + *ev + ": expected a finite number of stops");
    s.exposure_ev = *d;
  }
  if (auto t = args.value("--tonemap")) {
    const auto curve = parse_tone_curve(*t);
    if (!curve) fail(ErrorKind::Usage, "--tonemap " + *t + ": expected neutral or clamp");
    s.tonemap = *curve;
  }
  if (auto ppd = args.value("--ppd")) {
    const auto d = parse_real(*ppd);
    if (!d || !std::isfinite(*d) || *d <= 0 || *d > 1e4) fail(ErrorKind::Usage, "--ppd " + *ppd + ": expected a number > 0");
    s.ppd = float(*d);
  }
  return s;
}

FlipThresholds flip_thresholds(const Args& args) {
  FlipThresholds t;
  if (auto st = args.value("--flip-statistic")) t.statistic = parse_flip_statistic(*st);
  t.fail = threshold(args, "--flip-fail", "--flip-fail", t.fail);
  t.warn = threshold(args, "--flip-warn", "--flip-warn", t.warn);
  return t;
}

struct DiffOutputs {
  OutputSet files;
  std::optional<std::string> heatmap, json;
  bool json_stdout = false, quiet = false;
};

// Both outputs declared first: refused at once when unwritable, colliding,
// or one of the images compared; committed together.
void declare_outputs(const Args& args, const std::string& path_a, const std::string& path_b, DiffOutputs& o) {
  o.quiet = args.flag("-q") || args.flag("--quiet");
  o.json = args.value("--json");
  o.json_stdout = o.json && *o.json == "-";
  o.heatmap = args.value("--heatmap");
  if (o.heatmap) o.files.add(*o.heatmap, "--heatmap");
  if (o.json && !o.json_stdout) o.files.add(*o.json, "--json");
  // --json - writes to stdout outside the set: the heatmap may not go there too.
  if (o.json_stdout && o.heatmap && identify(*o.heatmap).same_file(identify("/dev/stdout")))
    fail(ErrorKind::Usage, "--heatmap " + *o.heatmap + ": the same file as --json - (stdout; two outputs of one run)");
  InputSet inputs;
  inputs.add(path_a);
  inputs.add(path_b);
  o.files.refuse_inputs(inputs);
}

void finish(DiffOutputs& o, const nlohmann::json& json, const std::string& report, const std::string& verdict) {
  std::string json_text;
  // utf8_json: a path that is not UTF-8 is written with \xHH, not an exception.
  if (o.json) json_text = utf8_json(json).dump(2) + "\n";
  if (o.json && !o.json_stdout) o.files.stage(*o.json, std::vector<unsigned char>(json_text.begin(), json_text.end()));
  o.files.commit();
  if (o.json_stdout) std::fputs(json_text.c_str(), stdout);
  if (!o.json_stdout) {
    if (!o.quiet) std::fputs(report.c_str(), stdout);
    std::printf("%s\n", verdict.c_str());
  }
}

CompareThresholds idiff_thresholds(const Args& args) {
  CompareThresholds t;
  const double relative = threshold(args, "--relative", "--relative", 0.0);
  t.fail = threshold(args, "--fail", "-fail", t.fail);
  t.fail_percent = threshold(args, "--fail-percent", "-failpercent", t.fail_percent);
  t.hard_fail = threshold(args, "--hard-fail", "-hardfail", t.hard_fail);
  t.fail_relative = threshold(args, "--fail-relative", "-failrelative", relative);
  t.allow_failures = (long long)threshold(args, "--allow-failures", "-allowfailures", 0);
  t.warn = threshold(args, "--warn", "-warn", t.warn);
  t.warn_percent = threshold(args, "--warn-percent", "-warnpercent", t.warn_percent);
  t.hard_warn = threshold(args, "--hard-warn", "-hardwarn", t.hard_warn);
  t.warn_relative = threshold(args, "--warn-relative", "-warnrelative", relative);
  return t;
}

CompareResult idiff_figures(const Image& a, const Image& b, const CompareThresholds& t, const Args& args,
                            const std::string& path_a, const std::string& path_b) {
  std::vector<std::string> channels;
  if (auto c = args.value("--channels")) channels = split_list(*c);
  try {
    return compare_images(a, b, t, channels);
  } catch (const Error& e) {
    throw Error(e.kind(), "cannot compare " + path_a + " and " + path_b + ": " + e.what());
  }
}

// --metric flip: FLIP decides; EXR pairs keep idiff's figures beside it.
int run_flip_diff(const Args& args, const std::string& path_a, const std::string& path_b) {
  const bool png = is_png(path_a) || is_png(path_b);
  if (png && !(is_png(path_a) && is_png(path_b))) fail(ErrorKind::Usage, "--metric flip compares two EXRs or two PNGs");
  const FlipSettings settings = flip_settings(args, png);
  const FlipThresholds ft = flip_thresholds(args);
  const CompareThresholds t = idiff_thresholds(args);
  DiffOutputs out;
  declare_outputs(args, path_a, path_b, out);
  const Image a = png ? read_png_linear(path_a) : read_exr(path_a);
  const Image b = png ? read_png_linear(path_b) : read_exr(path_b);
  FlipComparison f;
  try {
    f = compare_flip(a, b, settings, ft);
  } catch (const Error& e) {
    throw Error(e.kind(), "cannot compare " + path_a + " and " + path_b + ": " + e.what());
  }
  nlohmann::json j{{"a", path_a}, {"b", path_b}, {"width", f.width}, {"height", f.height}};
  std::string report = "Comparing \"" + path_a + "\" and \"" + path_b + "\"\n";
  if (!png) {
    const CompareResult r = idiff_figures(a, b, t, args, path_a, path_b);
    j = diff_json(r, t, path_a, path_b);
    j["idiff_verdict"] = to_string(r.verdict);
    report = diff_text_report(r, t, path_a, path_b);
  }
  j["metric"] = "flip";
  j["verdict"] = to_string(f.verdict);
  j["flip"] = flip_json(f, ft);
  report += flip_text_report(f, ft);
  if (out.heatmap) out.files.stage(*out.heatmap, encode_flip_heatmap(*out.heatmap, f.width, f.height, f.error));
  finish(out, j, report, flip_verdict_line(f, ft));
  return f.verdict == Verdict::Fail ? 1 : 0;
}

int run_idiff(const Args& args, const std::string& path_a, const std::string& path_b) {
  const CompareThresholds t = idiff_thresholds(args);
  HeatmapOptions heat;
  heat.scale_max = threshold(args, "--heatmap-max", "--heatmap-max", 0.0);
  heat.mark = t.fail;
  DiffOutputs out;
  declare_outputs(args, path_a, path_b, out);
  const Image a = read_exr(path_a);
  const Image b = read_exr(path_b);
  const CompareResult r = idiff_figures(a, b, t, args, path_a, path_b);
  if (out.heatmap) out.files.stage(*out.heatmap, encode_heatmap(*out.heatmap, r, heat));
  finish(out, diff_json(r, t, path_a, path_b), diff_text_report(r, t, path_a, path_b), verdict_line(r, t));
  return r.verdict == Verdict::Fail ? 1 : 0;
}

int run_diff(const std::vector<std::string>& argv) {
  Args args(argv, option_spec(diff_command_line()));
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(diff_command_line()).c_str(), stdout);
    return 0;
  }
  if (args.positionals().size() != 2) fail(ErrorKind::Usage, "diff needs two images (see vkphong diff --help)");
  const std::string path_a = args.positionals()[0], path_b = args.positionals()[1];
  const std::string metric = args.value("--metric").value_or("idiff");
  if (metric == "flip") return run_flip_diff(args, path_a, path_b);
  if (metric != "idiff") fail(ErrorKind::Usage, "--metric " + metric + ": expected idiff or flip");
  for (const char* flip_only : {"--flip-mode", "--exposure", "--tonemap", "--ppd", "--flip-statistic", "--flip-fail", "--flip-warn"})
    if (args.value(flip_only)) fail(ErrorKind::Usage, std::string(flip_only) + " needs --metric flip");
  return run_idiff(args, path_a, path_b);
}

}  // namespace

int diff_command(const std::vector<std::string>& argv) {
  try {
    return run_diff(argv);
  } catch (const Error& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "vkphong: error: %s\n", terminal_text(msg).c_str());
    return 2;
  }
}

}  // namespace vkphong::cli
