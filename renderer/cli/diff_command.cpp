// vkphong diff A.exr B.exr: idiff's figures and verdict, exit 0 (within
// tolerance), 1 (not), 2 (cannot compare: unreadable file, different sizes or
// channels, bad options). Every error, of any kind, is mapped to 2 here, so a
// CI script can tell "the images differ" (1) from "the check is broken" (2).
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "regress/figures.h"
#include "image/atomic_file.h"
#include "image/compare.h"
#include "image/exr.h"
#include "image/heatmap.h"
#include "util/error.h"
#include "util/parse.h"
#include "util/utf8.h"

namespace vkphong::cli {
using namespace vkphong::regress;

const char* const kDiffHelp =
    "usage: vkphong diff A.exr B.exr [options]\n"
    "\n"
    "Compares two EXR images as OpenImageIO's idiff does and prints the mean,\n"
    "RMS, PSNR, max (with its pixel), relative error and the share of pixels\n"
    "over the thresholds. Exit 0: within tolerance (PASS or WARNING), 1: not\n"
    "(FAILURE), 2: cannot compare (unreadable file, different size or channels,\n"
    "bad option). A value fails when |a-b| > fail and |a-b| > relative*(|a|+|b|)/2.\n"
    "\n"
    "options (idiff's spelling, e.g. -failpercent, is accepted too):\n"
    "  --fail T              failure threshold on |a-b| (default 1e-6)\n"
    "  --fail-percent P      allowed percentage of failing pixels (default 0)\n"
    "  --hard-fail T         fail if any value differs by more (default inf)\n"
    "  --fail-relative R     relative failure threshold (default 0)\n"
    "  --allow-failures N    failing pixels allowed by count (default 0)\n"
    "  --warn T, --warn-percent P, --hard-warn T, --warn-relative R\n"
    "                        the same for warnings (default 1e-6, 0, inf, 0)\n"
    "  --relative R          --fail-relative R and --warn-relative R\n"
    "  --channels LIST       compare only these, e.g. R,G,B (default: all, which\n"
    "                        must be the same names in both files)\n"
    "  --json FILE           the figures as JSON (FILE '-': stdout, no text report)\n"
    "  --heatmap OUT.png     the per-pixel max error as a colour map with a legend\n"
    "  --heatmap-max E       the error at the top of the heatmap's scale\n"
    "                        (default: the largest error)\n"
    "  -q, --quiet           print only the verdict line\n"
    "  -h, --help            this text\n";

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

int run_diff(const std::vector<std::string>& argv) {
  OptionSpec spec{{"--fail", "-fail", "--fail-percent", "-failpercent", "--hard-fail", "-hardfail", "--fail-relative",
                   "-failrelative", "--allow-failures", "-allowfailures", "--warn", "-warn", "--warn-percent",
                   "-warnpercent", "--hard-warn", "-hardwarn", "--warn-relative", "-warnrelative", "--relative",
                   "--channels", "--json", "--heatmap", "--heatmap-max"},
                  {"-q", "--quiet", "-h", "--help"}};
  Args args(argv, spec);
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(kDiffHelp, stdout);
    return 0;
  }
  if (args.positionals().size() != 2) fail(ErrorKind::Usage, "diff needs two images (see vkphong diff --help)");
  const std::string path_a = args.positionals()[0], path_b = args.positionals()[1];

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
  std::vector<std::string> channels;
  if (auto c = args.value("--channels")) channels = split_list(*c);
  HeatmapOptions heat;
  heat.scale_max = threshold(args, "--heatmap-max", "--heatmap-max", 0.0);
  heat.mark = t.fail;
  const bool quiet = args.flag("-q") || args.flag("--quiet");
  const auto json_path = args.value("--json");
  const bool json_stdout = json_path && *json_path == "-";

  // Both outputs declared first: refused at once when unwritable, colliding,
  // or one of the images compared; committed together.
  OutputSet outputs;
  const auto heatmap_path = args.value("--heatmap");
  if (heatmap_path) outputs.add(*heatmap_path, "--heatmap");
  if (json_path && !json_stdout) outputs.add(*json_path, "--json");
  // --json - writes to stdout outside the set: the heatmap may not go there too.
  if (json_stdout && heatmap_path && identify(*heatmap_path).same_file(identify("/dev/stdout")))
    fail(ErrorKind::Usage, "--heatmap " + *heatmap_path + ": the same file as --json - (stdout; two outputs of one run)");
  InputSet inputs;
  inputs.add(path_a);
  inputs.add(path_b);
  outputs.refuse_inputs(inputs);

  const Image a = read_exr(path_a);
  const Image b = read_exr(path_b);
  CompareResult r;
  try {
    r = compare_images(a, b, t, channels);
  } catch (const Error& e) {
    throw Error(e.kind(), "cannot compare " + path_a + " and " + path_b + ": " + e.what());
  }

  if (heatmap_path) outputs.stage(*heatmap_path, encode_heatmap(*heatmap_path, r, heat));
  std::string json_text;
  // utf8_json: a path that is not UTF-8 is written with \xHH, not an exception.
  if (json_path) json_text = utf8_json(diff_json(r, t, path_a, path_b)).dump(2) + "\n";
  if (json_path && !json_stdout) outputs.stage(*json_path, std::vector<unsigned char>(json_text.begin(), json_text.end()));
  outputs.commit();
  if (json_stdout) std::fputs(json_text.c_str(), stdout);
  if (!json_stdout) {
    if (!quiet) std::fputs(diff_text_report(r, t, path_a, path_b).c_str(), stdout);
    std::printf("%s\n", verdict_line(r, t).c_str());
  }
  return r.verdict == Verdict::Fail ? 1 : 0;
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
