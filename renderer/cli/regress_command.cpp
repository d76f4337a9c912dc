// vkphong regress MANIFEST: render every case (or this shard's), compare with
// the goldens, write a JUnit XML and an HTML report. Exit 0: no failures
// (passes, warnings, skips, updates), 1: a case failed, errored or has no
// golden, 2: usage or manifest error.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "image/atomic_file.h"
#include "regress/figures.h"
#include "regress/html.h"
#include "regress/junit.h"
#include "regress/manifest.h"
#include "regress/runner.h"
#include "util/error.h"
#include "util/parse.h"

namespace vkphong::cli {

const char* const kRegressHelp =
    "usage: vkphong regress MANIFEST.json [options]\n"
    "\n"
    "Renders each case of the manifest with `vkphong render` (one child process\n"
    "per case), compares it with its golden EXR as `vkphong diff` does, and writes\n"
    "OUT/junit.xml, OUT/report.html (failures first: golden, new image, heatmap)\n"
    "and OUT/results.json. Format: docs/regression.md.\n"
    "Exit 0: no failures; 1: a case failed, errored or has no golden; 2: usage or\n"
    "manifest error.\n"
    "\n"
    "options:\n"
    "  -o, --out DIR     output folder (default regress-out)\n"
    "  --junit FILE      the JUnit XML report (default OUT/junit.xml)\n"
    "  -j, --jobs N      cases rendered in parallel (default 1)\n"
    "  --shard I/N       run only shard I of N (0 <= I < N): the cases whose\n"
    "                    manifest index mod N is I. Default: $TEST_SHARD_INDEX and\n"
    "                    $TEST_TOTAL_SHARDS when set (as Bazel sets them), else 0/1\n"
    "  --only NAMES      only these cases (comma-separated names)\n"
    "  --update          rewrite the goldens of failing or missing cases, list them\n"
    "  --vkphong BIN     the binary that renders (default: this one)\n"
    "  --progress, --no-progress\n"
    "                    a progress line on stderr (default: when it is a terminal)\n"
    "  -h, --help        this text\n";

namespace {

using namespace vkphong::regress;

int parse_int(const std::string& s, const std::string& what) {
  const auto v = parse_integer(s);
  if (!v || *v < 0 || *v > 1000000) fail(ErrorKind::Usage, what + " " + s + ": expected an integer");
  return int(*v);
}

std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) fail(ErrorKind::Usage, "--shard " + s + ": expected I/N, e.g. 0/4");
  return {parse_int(s.substr(0, slash), "--shard"), parse_int(s.substr(slash + 1), "--shard")};
}

std::string self_binary() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) fail(ErrorKind::Io, "cannot find the vkphong binary (/proc/self/exe); pass --vkphong BIN");
  return p.string();
}

void write_text(const std::string& path, const std::string& text) {
  write_bytes_atomically(path, std::vector<unsigned char>(text.begin(), text.end()));
}

nlohmann::json results_json(const std::vector<CaseResult>& results) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json j;
    j["name"] = r.c->name;
    j["outcome"] = to_string(r.outcome);
    j["message"] = r.message;
    if (!r.was.empty()) j["was"] = r.was;
    j["golden"] = r.c->golden;
    j["seconds"] = r.seconds;
    if (r.compare) j["figures"] = diff_json(*r.compare, r.c->thresholds, r.c->golden, r.new_exr);
    arr.push_back(j);
  }
  return arr;
}

}  // namespace

int regress_command(const std::vector<std::string>& raw_argv) {
  std::vector<std::string> argv;  // "-j4" as make spells it: "-j 4"
  for (const auto& a : raw_argv) {
    if (a.size() > 2 && a.rfind("-j", 0) == 0 && a.find_first_not_of("0123456789", 2) == std::string::npos) {
      argv.push_back("-j");
      argv.push_back(a.substr(2));
    } else {
      argv.push_back(a);
    }
  }
  OptionSpec spec{{"-o", "--out", "--junit", "-j", "--jobs", "--shard", "--only", "--vkphong"},
                  {"--update", "--progress", "--no-progress", "-h", "--help"}};
  Args args(argv, spec);
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(kRegressHelp, stdout);
    return 0;
  }
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "regress needs one manifest (see vkphong regress --help)");
  const auto start = std::chrono::steady_clock::now();

  int shard_index = 0, shard_count = 1;
  if (auto s = args.value("--shard")) {
    std::tie(shard_index, shard_count) = parse_shard(*s);
  } else {
    const char* i = std::getenv("TEST_SHARD_INDEX");
    const char* n = std::getenv("TEST_TOTAL_SHARDS");
    if (i && n && *i && *n) {
      shard_index = parse_int(i, "TEST_SHARD_INDEX");
      shard_count = parse_int(n, "TEST_TOTAL_SHARDS");
    }
  }
  // Bazel asks a test runner that shards to say so by touching this file.
  if (const char* status = std::getenv("TEST_SHARD_STATUS_FILE"); status && *status) std::ofstream(status, std::ios::app);

  RunOptions run;
  run.out_dir = args.value("-o").value_or(args.value("--out").value_or("regress-out"));
  auto jobs = args.value("-j") ? args.value("-j") : args.value("--jobs");
  run.jobs = jobs ? std::max(1, parse_int(*jobs, "--jobs")) : 1;
  run.update = args.flag("--update");
  run.progress = args.flag("--progress") || (!args.flag("--no-progress") && isatty(2));
  run.vkphong = args.value("--vkphong").value_or(self_binary());

  Manifest m;
  try {
    m = load_manifest(args.positionals()[0]);
  } catch (const Error& e) {
    throw Error(ErrorKind::Usage, e.what());  // a broken manifest is the caller's mistake: exit 2
  }
  std::vector<size_t> selected = shard_cases(m.cases.size(), shard_index, shard_count);
  if (auto only = args.value("--only")) {
    std::vector<std::string> names;
    size_t p = 0;
    while (p <= only->size()) {
      const size_t q = std::min(only->find(',', p), only->size());
      if (q > p) names.push_back(only->substr(p, q - p));
      p = q + 1;
    }
    for (const auto& n : names) {
      bool found = false;
      for (const auto& c : m.cases) found = found || c.name == n;
      if (!found) fail(ErrorKind::Usage, "--only: no case named " + n + " in " + m.path);
    }
    std::vector<size_t> kept;
    for (size_t i : selected)
      if (std::find(names.begin(), names.end(), m.cases[i].name) != names.end()) kept.push_back(i);
    selected = kept;
  }
  std::error_code ec;
  std::filesystem::create_directories(run.out_dir, ec);
  if (!std::filesystem::is_directory(run.out_dir)) fail(ErrorKind::Io, "cannot create the output folder " + run.out_dir);

  const std::vector<CaseResult> results = run_cases(m, selected, run);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string stem = std::filesystem::path(m.path).stem().string();
  const std::string suite = "vkphong.regress." + stem +
                            (shard_count > 1 ? ".shard" + std::to_string(shard_index) + "of" + std::to_string(shard_count) : "");
  const std::string junit = args.value("--junit").value_or(run.out_dir + "/junit.xml");
  write_text(junit, junit_xml(suite, results, seconds));
  const std::string html = run.out_dir + "/report.html";
  write_text(html, html_report("vkphong regress: " + m.path +
                                   (shard_count > 1 ? " (shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) + ")" : ""),
                               results, seconds));
  write_text(run.out_dir + "/results.json", results_json(results).dump(2) + "\n");

  size_t failures = 0;
  std::map<std::string, int> counts;
  for (const auto& r : results) {
    counts[to_string(r.outcome)]++;
    if (is_failure(r.outcome)) {
      ++failures;
      std::printf("%s: %s: %s\n", to_string(r.outcome), r.c->name.c_str(), r.message.c_str());
    } else if (r.outcome == Outcome::Updated) {
      std::printf("updated: %s (was %s)\n", r.c->golden.c_str(), r.was.c_str());
    } else if (r.outcome == Outcome::Skipped) {
      std::printf("skipped: %s: %s\n", r.c->name.c_str(), r.message.c_str());
    }
  }
  std::string summary;
  for (const char* k : {"pass", "warn", "updated", "skipped", "fail", "missing", "error"})
    if (counts.count(k)) summary += (summary.empty() ? "" : ", ") + std::to_string(counts[k]) + " " + k;
  std::printf("regress: %zu of %zu cases (shard %d/%d): %s in %.1f s; report %s, JUnit %s\n", results.size(),
              m.cases.size(), shard_index, shard_count, summary.empty() ? "none run" : summary.c_str(), seconds,
              html.c_str(), junit.c_str());
  return failures ? 1 : 0;
}

}  // namespace vkphong::cli
