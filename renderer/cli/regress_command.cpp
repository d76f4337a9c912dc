// vkphong regress MANIFEST: render every case (or this shard's), compare with
// the goldens, write a JUnit XML and an HTML report. Exit 0: no failures
// (passes, warnings, skips, updates), 1: a case failed, errored or has no
// golden, 2: usage or manifest error.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "image/atomic_file.h"
#include "regress/case_folder.h"
#include "regress/ci_annotations.h"
#include "regress/figures.h"
#include "regress/golden_lookup.h"
#include "regress/html.h"
#include "regress/junit.h"
#include "regress/manifest.h"
#include "regress/merge.h"
#include "regress/results_file.h"
#include "regress/runner.h"
#include "regress/sharding.h"
#include "util/error.h"
#include "util/parse.h"
#include "util/utf8.h"

namespace vkphong::cli {

// The command's option table: data, a row per option, as long as its --help.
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
               "CI=true: a missing golden fails and is never written"),
          valued({"--vkphong"}, "BIN", Completes::Files, "the binary that renders (default: this one)"),
          flag({"--progress"}, ""),
          flag({"--no-progress"}, "a progress line on stderr (default: when it is a terminal)"),
          flag({"-h", "--help"}, "this text"),
      },
      "json"};
  return command;
}

namespace {

using namespace vkphong::regress;

int parse_int(const std::string& s, const std::string& what, long long min, long long max) {
  const auto v = parse_integer(s);
  if (!v) fail(ErrorKind::Usage, what + " " + s + ": expected an integer");
  if (*v < min || *v > max)
    fail(ErrorKind::Usage, what + " " + s + ": expected " + std::to_string(min) + " to " + std::to_string(max));
  return int(*v);
}

std::string self_binary() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) fail(ErrorKind::Io, "cannot find the vkphong binary (/proc/self/exe); pass --vkphong BIN");
  return p.string();
}

void stage_text(OutputSet& outputs, const std::string& path, const std::string& text) {
  outputs.stage(path, std::vector<unsigned char>(text.begin(), text.end()));
}

// The folders a run created before it started any case: removed again
// (those still empty, deepest first) when the run is refused before that.
class MadeFolders {
 public:
  MadeFolders() = default;
  MadeFolders(const MadeFolders&) = delete;
  MadeFolders& operator=(const MadeFolders&) = delete;
  ~MadeFolders() {
    if (!kept_)
      for (auto it = made_.rbegin(); it != made_.rend(); ++it) rmdir(it->c_str());
  }
  // Before `dir` is created: notes each level of it that does not exist yet.
  void note(const std::string& dir) {
    std::vector<std::string> missing;
    std::error_code ec;
    for (std::filesystem::path p = dir; !p.empty() && !std::filesystem::exists(std::filesystem::symlink_status(p, ec));
         p = p.parent_path())
      missing.push_back(p.string());
    made_.insert(made_.end(), missing.rbegin(), missing.rend());
  }
  void keep() { kept_ = true; }

 private:
  std::vector<std::string> made_;
  bool kept_ = false;
};

// create_directories, with the reason in one line when it fails.
void make_folder(const std::string& dir, const std::string& what, MadeFolders& made) {
  made.note(dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(ErrorKind::Io, "cannot create " + what + " " + dir + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) fail(ErrorKind::Io, "cannot create " + what + " " + dir + ": not a directory");
}

[[noreturn]] void refuse_golden(size_t index, const Case& c, const std::string& why) {
  fail(ErrorKind::Usage, "cases[" + std::to_string(index) + "] (\"" + c.name + "\"): golden \"" + c.golden_as_written +
                             "\": " + why + "; --update writes goldens only inside the manifest's folder");
}

// --update writes c's golden: it must lie inside the manifest's folder by its
// resolved path (no absolute path, no "../", no symlink out). Creates the
// folders it needs (inside).
void confine_golden(const Manifest& m, const Case& c, MadeFolders& made) {
  namespace fs = std::filesystem;
  const size_t index = size_t(&c - m.cases.data());
  const fs::path written(c.golden_as_written);
  if (written.is_absolute()) refuse_golden(index, c, "an absolute path");
  const fs::path normal = written.lexically_normal();
  if (normal.empty() || *normal.begin() == "..") refuse_golden(index, c, "leaves the folder");
  if (normal == "." || !written.has_filename()) refuse_golden(index, c, "names a folder, not a file");
  std::error_code ec;
  const fs::path root = fs::canonical(m.dir, ec);
  if (ec) fail(ErrorKind::Io, "cannot resolve the manifest's folder " + m.dir + ": " + ec.message());
  // The deepest part that exists, resolved (symlinks followed); the rest is
  // lexical and, being free of "..", stays below it.
  fs::path existing = root / normal;
  while (existing != root && !fs::exists(fs::symlink_status(existing, ec))) existing = existing.parent_path();
  const fs::path real = fs::canonical(existing, ec);
  if (ec) refuse_golden(index, c, "cannot be resolved (" + ec.message() + ")");
  const fs::path rest = (root / normal).lexically_relative(existing);
  const fs::path resolved = rest == "." ? real : (real / rest).lexically_normal();
  auto [r, q] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (r != root.end() || resolved == root) refuse_golden(index, c, "resolves to " + resolved.string() + ", outside the folder");
  // Regress does not know which buffers and images a scene reads; whatever an
  // existing golden is, it must be an EXR to be replaced (not a buffer, a
  // texture, a README).
  struct stat st {};
  if (lstat(resolved.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) refuse_golden(index, c, "a folder, not a file");
    // Opened without blocking and judged by fstat: a FIFO there cannot hang the check.
    const int fd = open(resolved.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    char magic[4] = {};
    const bool regular = fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    const bool exr = regular && read(fd, magic, 4) == 4 && std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0;
    if (fd >= 0) close(fd);
    if (!regular) refuse_golden(index, c, "not a regular file");
    if (!exr) refuse_golden(index, c, "an existing file that is not an EXR image");
  }
  make_folder(resolved.parent_path().string(), "the golden's folder", made);
}

// The files a case writes in OUT/cases/NAME/ must not be inputs either.
void refuse_case_files_as_inputs(const Manifest& m, const std::vector<size_t>& selected, const std::string& out,
                                 const InputSet& inputs) {
  for (size_t i : selected)
    for (const char* f : {"new.exr", "new.png", "golden.png", "heatmap.png", "render.log"}) {
      const std::string file = out + "/cases/" + m.cases[i].name + "/" + f;
      if (const std::string* in = inputs.find(file))
        fail(ErrorKind::Usage, "-o " + out + ": case " + m.cases[i].name + " would write " + file + ", which is the input " +
                                   *in + "; choose another output folder");
    }
}

// The cases of `selected` named in --only's comma-separated `list`.
std::vector<size_t> only_cases(const Manifest& m, const std::vector<size_t>& selected, const std::string& list) {
  // An empty list (a CI variable that was not set) would run nothing and pass.
  if (list.find_first_not_of(", ") == std::string::npos)
    fail(ErrorKind::Usage, "--only '" + list + "': no case names (to run every case, leave --only out)");
  std::vector<std::string> names;
  size_t p = 0;
  while (p <= list.size()) {
    const size_t q = std::min(list.find(',', p), list.size());
    if (q > p) names.push_back(list.substr(p, q - p));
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
  return kept;
}

int merge_command(const Args& args, const std::string& out) {
  for (const char* o : {"-o", "--out", "--junit", "-j", "--jobs", "--shard", "--only", "--vkphong", "--timeout"})
    if (args.value(o)) fail(ErrorKind::Usage, std::string("--merge renders nothing: ") + o + " does not apply");
  for (const char* f : {"--update", "--progress", "--no-progress"})
    if (args.flag(f)) fail(ErrorKind::Usage, std::string("--merge renders nothing: ") + f + " does not apply");
  return merge_shard_outputs(out, args.positionals()).failures ? 1 : 0;
}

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

RunOptions run_options_from(const Args& args) {
  RunOptions run;
  run.out_dir = args.value("-o", "--out").value_or("regress-out");
  if (run.out_dir.empty()) fail(ErrorKind::Usage, "-o: empty folder name");
  auto jobs = args.value("-j", "--jobs");
  run.jobs = jobs ? parse_int(*jobs, "--jobs", 1, 1024) : 1;
  if (auto t = args.value("--timeout")) {
    char* end = nullptr;
    run.timeout_seconds = std::strtod(t->c_str(), &end);
    if (t->empty() || *end != '\0' || !(run.timeout_seconds > 0) || run.timeout_seconds > 86400)
      fail(ErrorKind::Usage, "--timeout " + *t + ": expected seconds, a number > 0 and at most 86400");
  }
  run.update = args.flag("--update");
  run.progress = args.flag("--progress") || (!args.flag("--no-progress") && isatty(2));
  run.vkphong = args.value("--vkphong").value_or(self_binary());
  return run;
}

struct ReportPaths {
  std::string junit, html, results;
};

// The run's three reports, staged in `outputs` (committed with the goldens).
void stage_reports(OutputSet& outputs, const ReportPaths& paths, RunInfo info, const std::vector<CaseResult>& results) {
  const bool sharded = info.shard_count > 1;
  const std::string index = std::to_string(info.shard_index), count = std::to_string(info.shard_count);
  info.suite = "vkphong.regress." + std::filesystem::path(info.manifest).stem().string() +
               (sharded ? ".shard" + index + "of" + count : "");
  stage_text(outputs, paths.junit, junit_xml(info.suite, results, info.seconds));
  stage_text(outputs, paths.html,
             html_report("vkphong regress: " + info.manifest + (sharded ? " (shard " + index + "/" + count + ")" : ""),
                         results, info.seconds));
  stage_text(outputs, paths.results, results_document(info, results).dump(2) + "\n");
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
  Args args(argv, option_spec(regress_command_line()));
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(regress_command_line()).c_str(), stdout);
    return 0;
  }
  if (auto out = args.value("--merge")) return merge_command(args, *out);
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "regress needs one manifest (see vkphong regress --help)");
  const auto start = std::chrono::steady_clock::now();

  const Shard shard = resolve_shard(args.value("--shard"));
  const int shard_index = shard.index, shard_count = shard.count;
  touch_shard_status_file();

  RunOptions run = run_options_from(args);
  run.no_new_goldens = in_ci();  // CI=true: a missing golden fails, never written
  Manifest m;
  try {
    m = load_manifest(args.positionals()[0]);
  } catch (const Error& e) {
    throw Error(ErrorKind::Usage, e.what());  // a broken manifest is the caller's mistake: exit 2
  }
  std::vector<size_t> selected = shard_cases(m.cases.size(), shard_index, shard_count);
  if (auto only = args.value("--only")) selected = only_cases(m, selected, *only);
  MadeFolders made;  // removed again if the run is refused before its first case
  make_folder(run.out_dir, "the output folder", made);
  made.note(run.out_dir + "/cases");
  own_folder(run.out_dir + "/cases");  // regress's own: a link there is replaced, never followed

  // Every file this run writes at the end, declared now (refused at once when
  // unwritable, colliding or an input) and committed together after the
  // cases: the reports and, with --update, the new goldens.
  OutputSet outputs;
  // Inside OUT regress owns the tree: a link, FIFO or device at a report's
  // name is replaced, never followed. A --junit FILE is the user's own.
  const std::string junit = args.value("--junit").value_or(run.out_dir + "/junit.xml");
  const std::string html = run.out_dir + "/report.html", results_path = run.out_dir + "/results.json";
  outputs.add(junit, "--junit", args.value("--junit") ? Place::User : Place::Owned);
  outputs.add(html, "-o", Place::Owned);
  outputs.add(results_path, "-o", Place::Owned);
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

  made.keep();
  const std::vector<CaseResult> results = run_cases(m, selected, run);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  RunInfo info;
  info.manifest = m.path;
  info.manifest_cases = m.cases.size();
  info.shard_index = shard_index;
  info.shard_count = shard_count;
  info.filtered = args.value("--only").has_value();
  info.seconds = seconds;
  stage_reports(outputs, {junit, html, results_path}, info, results);
  outputs.commit();

  const size_t failures = print_results(results);
  for (const std::string& g : unused_goldens(m)) std::printf("unused golden: %s (no case names it)\n", terminal_text(g).c_str());
  report_to_ci("vkphong regress: " + m.path, results, m.path);  // GitHub Actions: annotations, job summary
  std::printf("regress: %zu of %zu cases (shard %d/%d): %s in %.1f s; report %s, JUnit %s\n", results.size(),
              m.cases.size(), shard_index, shard_count, outcome_counts(results).c_str(), seconds, html.c_str(),
              junit.c_str());
  return failures ? 1 : 0;
}

}  // namespace vkphong::cli
