// vkphong regress MANIFEST: render every case (or this shard's), compare with
// the goldens, write a JUnit XML and an HTML report. Exit 0: no failures
// (passes, warnings, skips, updates), 1: a case failed, errored or has no
// golden, 2: usage or manifest error.
// The parts: cli/regress_arguments.cpp (the options), cli/regress_device.cpp
// (the device key the goldens are chosen for), regress/golden_confinement.cpp
// (what --update may write), regress/run_reports.cpp (results.json and the
// reports rebuilt from it).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli/commands.h"
#include "cli/regress_arguments.h"
#include "cli/regress_device.h"
#include "image/atomic_file.h"
#include "regress/case_folder.h"
#include "regress/ci_annotations.h"
#include "regress/golden_confinement.h"
#include "regress/golden_lookup.h"
#include "regress/manifest.h"
#include "regress/merge.h"
#include "regress/run_reports.h"
#include "regress/runner.h"
#include "regress/sharding.h"
#include "util/error.h"
#include "util/utf8.h"

namespace vkphong::cli {

// Over 60 lines on purpose: the command's option table, data, a row per option
// (as long as its --help).
// regress_arguments.cpp parses with it; --merge refuses its run options.
const CommandLine& regress_command_line() {
  static const CommandLine command{
      "regress",
      "usage: vkphong regress MANIFEST.json [options]\n"
      "\n"
      "Renders each case of the manifest with `vkphong render` (one child process\n"
      "per case), compares it with its golden EXR as `vkphong diff` does, and writes\n"
      "OUT/junit.xml, OUT/report.html (failures first: golden, new image, heatmap)\n"
      "and OUT/results.json. Format: docs/regression.md.\n"
      "Exit 0: no failures; 1: a case failed, errored or has no golden; 2: usage or\n"
      "manifest error.\n"
      "\n"
      "options:\n",
      20,
      {
          valued({"-o", "--out"}, "DIR", Completes::Dirs, "output folder (default regress-out)"),
          valued({"--junit"}, "FILE", Completes::Files, "the JUnit XML report (default OUT/junit.xml)"),
          valued({"-j", "--jobs"}, "N", Completes::Text, "cases rendered in parallel (default 1)"),
          valued({"--timeout"}, "S", Completes::Text,
                 "kill a case's render after S seconds and report it as an\n"
                 "error (default: the manifest's \"timeout\", else 300)"),
          valued({"--shard"}, "I/N", Completes::Text,
                 "run only shard I of N (0 <= I < N): the cases whose\n"
                 "manifest index mod N is I. Default: the CI's variables,\n"
                 "Bazel's TEST_SHARD_INDEX/TEST_TOTAL_SHARDS, GitLab's\n"
                 "CI_NODE_INDEX/CI_NODE_TOTAL (1-based), CircleCI's\n"
                 "CIRCLE_NODE_INDEX/CIRCLE_NODE_TOTAL; else 0/1"),
          valued({"--merge"}, "OUT DIR...", Completes::Dirs,
                 "render nothing: merge the output folders of shards (each\n"
                 "with results.json) into OUT: one JUnit file and one\n"
                 "report, rebuilt from the shards' results.json; every\n"
                 "shard of one manifest once; exit 1 if a case failed"),
          valued({"--only"}, "NAMES", Completes::Text, "only these cases (comma-separated names)"),
          flag({"--update"},
               "rewrite the goldens of failing or missing cases (with\n"
               "--only NAMES: of those), list them; passes are kept.\n"
               "CI=true: a missing golden fails and is never written.\n"
               "Goldens per device: NAME@DRIVER@VERSION.exr, then\n"
               "NAME@DRIVER.exr, then NAME.exr if the manifest's\n"
               "golden_device is this driver (docs/regression.md)"),
          valued({"--vkphong"}, "BIN", Completes::Files, "the binary that renders (default: this one)"),
          flag({"--progress"}, ""),
          flag({"--no-progress"}, "a progress line on stderr (default: when it is a terminal)"),
          help_row(),
      },
      "json"};
  return command;
}

namespace {

using namespace vkphong::regress;

// Each failing, updated and skipped case as a line on stdout; returns the failures.
size_t print_results(const std::vector<CaseResult>& results) {
  size_t failures = 0;
  for (const auto& r : results) {
    if (is_failure(r.outcome)) {
      ++failures;
      std::printf("%s: %s: %s\n", to_string(r.outcome), r.c->name.c_str(), terminal_text(r.message).c_str());
    } else if (r.outcome == Outcome::Updated) {
      std::printf("updated: %s (was %s)\n", terminal_text(r.c->golden).c_str(), terminal_text(r.was).c_str());
    } else if (r.outcome == Outcome::Skipped) {
      std::printf("skipped: %s: %s\n", r.c->name.c_str(), terminal_text(r.message).c_str());
    }
  }
  return failures;
}

// "3 pass, 1 fail", or "none run".
std::string outcome_counts(const std::vector<CaseResult>& results) {
  std::map<std::string, int> counts;
  for (const auto& r : results) counts[to_string(r.outcome)]++;
  std::string summary;
  for (const char* k : {"pass", "warn", "updated", "skipped", "fail", "missing", "error"})
    if (counts.count(k)) summary += (summary.empty() ? "" : ", ") + std::to_string(counts[k]) + " " + k;
  return summary.empty() ? "none run" : summary;
}

Manifest load_manifest_for_run(const std::string& path) {
  try {
    return load_manifest(path);
  } catch (const Error& e) {
    throw Error(ErrorKind::Usage, e.what());  // a broken manifest is the caller's mistake: exit 2
  }
}

// Every file the run writes at the end, declared in `outputs` before any case
// (refused at once when unwritable, colliding or an input) and committed
// together after the cases: the reports and, with --update, the new goldens.
void declare_regress_outputs(const Manifest& m, const std::vector<size_t>& selected, const ReportPaths& paths, bool user_junit,
                     RunOptions& run, OutputSet& outputs, MadeFolders& made) {
  // Inside OUT regress owns the tree: a link, FIFO or device at a report's
  // name is replaced, never followed. A --junit FILE is the user's own.
  outputs.add(paths.junit, "--junit", user_junit ? Place::User : Place::Owned);
  outputs.add(paths.html, "-o", Place::Owned);
  outputs.add(paths.results, "-o", Place::Owned);
  InputSet inputs;
  inputs.add(m.path);
  for (const Case& c : m.cases) {
    inputs.add(c.scene);
    if (!run.update) inputs.add(c.golden);
  }
  if (run.update) {
    for (size_t i : selected) {
      confine_golden(m, m.cases[i], made);
      outputs.add(m.cases[i].golden, "cases[" + std::to_string(i) + "] (\"" + m.cases[i].name + "\").golden");
    }
    run.goldens = &outputs;
  }
  outputs.refuse_inputs(inputs);
  // A case's working files are replaced as it runs: none may be an input,
  // nor a golden (which --update would otherwise lose with its case's new.exr).
  InputSet read_or_kept = inputs;
  for (const Case& c : m.cases) read_or_kept.add(c.golden);
  refuse_case_files_as_inputs(m, selected, run.out_dir, read_or_kept);
}

RunInfo run_info(const Manifest& m, const Shard& shard, bool filtered, const DeviceKey& device, double seconds) {
  RunInfo info;
  info.manifest = m.path;
  info.manifest_cases = m.cases.size();
  info.shard_index = shard.index;
  info.shard_count = shard.count;
  info.filtered = filtered;
  info.seconds = seconds;
  info.device = device;
  info.suite = "vkphong.regress." + std::filesystem::path(m.path).stem().string() +
               (shard.count > 1 ? ".shard" + std::to_string(shard.index) + "of" + std::to_string(shard.count) : "");
  return info;
}

// After the run: the failures, unused goldens, CI's annotations and the summary line on stdout.
void print_summary(const Manifest& m, const std::vector<CaseResult>& results, const RunInfo& info,
                   const ReportPaths& paths) {
  print_results(results);
  for (const std::string& g : unused_goldens(m)) std::printf("unused golden: %s (no case names it)\n", terminal_text(g).c_str());
  report_to_ci("vkphong regress: " + m.path, results, m.path);  // GitHub Actions: annotations, job summary
  const std::string device = info.device.known() ? info.device.text() : "unknown";
  std::printf("regress: %zu of %zu cases (shard %d/%d): %s in %.1f s; device %s; report %s, JUnit %s\n", results.size(),
              m.cases.size(), info.shard_index, info.shard_count, outcome_counts(results).c_str(), info.seconds,
              terminal_text(device).c_str(), paths.html.c_str(), paths.junit.c_str());
}

int run_manifest(const Args& args) {
  const auto start = std::chrono::steady_clock::now();
  const Shard shard = resolve_shard(args.value("--shard"));
  touch_shard_status_file();
  RunOptions run = run_options_from(args);
  Manifest m = load_manifest_for_run(args.positionals()[0]);
  const DeviceKey device = regress_device_key();
  choose_goldens(m, device);  // each case's golden for this device
  std::vector<size_t> selected = shard_cases(m.cases.size(), shard.index, shard.count);
  if (auto only = args.value("--only")) selected = only_cases(m, selected, *only);
  MadeFolders made;  // removed again if the run is refused before its first case
  make_folder(run.out_dir, "the output folder", made);
  made.note(run.out_dir + "/cases");
  own_folder(run.out_dir + "/cases");  // regress's own: a link there is replaced, never followed
  const ReportPaths paths{args.value("--junit").value_or(run.out_dir + "/junit.xml"), run.out_dir + "/report.html",
                          run.out_dir + "/results.json"};
  OutputSet outputs;
  declare_regress_outputs(m, selected, paths, args.value("--junit").has_value(), run, outputs, made);

  made.keep();
  const std::vector<CaseResult> results = run_cases(m, selected, run);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RunInfo info = run_info(m, shard, args.value("--only").has_value(), device, seconds);
  stage_reports(outputs, paths, info, results);
  outputs.commit();
  print_summary(m, results, info, paths);
  for (const auto& r : results)
    if (is_failure(r.outcome)) return 1;
  return 0;
}

}  // namespace

int regress_command(const std::vector<std::string>& raw_argv) {
  const Args args = parse_regress_arguments(raw_argv);
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(regress_command_line()).c_str(), stdout);
    return 0;
  }
  if (auto out = args.value("--merge")) {
    refuse_run_options_in_merge(args);
    return merge_shard_outputs(*out, args.positionals()).failures ? 1 : 0;
  }
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "regress needs one manifest (see vkphong regress --help)");
  return run_manifest(args);
}

}  // namespace vkphong::cli
