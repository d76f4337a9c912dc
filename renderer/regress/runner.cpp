#include "regress/runner.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "image/exr.h"
#include "image/heatmap.h"
#include "image/png.h"
#include "regress/case_folder.h"
#include "regress/figures.h"
#include "regress/flip_figures.h"
#include "regress/masks.h"
#include "regress/percentile_check.h"
#include "util/error.h"
#include "util/interrupts.h"

extern char** environ;

namespace vkphong::regress {

namespace fs = std::filesystem;

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Error: return "error";
    case Outcome::Missing: return "missing";
    case Outcome::Fail: return "fail";
    case Outcome::Updated: return "updated";
    case Outcome::Warn: return "warn";
    case Outcome::Pass: return "pass";
    case Outcome::Skipped: return "skipped";
  }
  return "?";
}

int report_rank(Outcome o) { return int(o); }
bool is_failure(Outcome o) { return o == Outcome::Error || o == Outcome::Missing || o == Outcome::Fail; }

std::vector<std::string> render_arguments(const Case& c, const std::string& output) {
  std::vector<std::string> a = {"render", "-o", output, "--size", c.size};
  if (!c.shading.empty()) a.insert(a.end(), {"--shading", c.shading});
  if (!c.specular.empty()) a.insert(a.end(), {"--specular", c.specular});
  if (!c.precision.empty()) a.insert(a.end(), {"--precision", c.precision});
  if (c.half) a.push_back("--half");
  if (!c.time.empty()) a.insert(a.end(), {"--time", c.time});
  if (!c.animation.empty()) a.insert(a.end(), {"--animation", c.animation});
  a.insert(a.end(), c.options.begin(), c.options.end());
  // The scene last, after "--": whatever it is spelled like, the child reads
  // it as the scene, never as an option (a scene "--png=/x" would otherwise
  // write /x). "./" on top, for a render that predates "--".
  a.push_back("--");
  a.push_back(c.scene.rfind('-', 0) == 0 ? "./" + c.scene : c.scene);
  return a;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct ChildExit {
  int status = 0;  // the exit status, or 128 + the signal
  bool timed_out = false;
};

// Runs `binary args...` with stdout and stderr to `log`, in its own process
// group (registered, so that a signal to regress takes it down too), for at
// most `timeout_seconds`: then SIGTERM to its group, SIGKILL 2 s later.
ChildExit run_child(const std::string& binary, const std::vector<std::string>& args, int log_fd,
                    double timeout_seconds) {
  std::vector<std::string> all = {binary};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // regress ignores SIGPIPE (a write error instead); the child starts with the default.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  int slot = -1;
  {
    const interrupts::Creating creating;  // registered before a signal's last sweep
    const int rc = posix_spawn(&pid, binary.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (rc != 0) fail(ErrorKind::Io, "cannot run " + binary + ": " + std::strerror(rc));
    slot = interrupts::add_child(pid);
  }
  ChildExit exit;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  for (int nap_ms = 1;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      interrupts::remove_child(slot);
      fail(ErrorKind::Io, std::string("waitpid failed for ") + binary + ": " + std::strerror(errno));
    }
    if (timeout_seconds > 0 && std::chrono::steady_clock::now() >= deadline) {
      status = interrupts::terminate_child(pid, 2000);
      exit.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(nap_ms));
    nap_ms = std::min(nap_ms * 2, 50);
  }
  interrupts::remove_child(slot);
  exit.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return exit;
}

void write_owned(const std::string& path, const std::vector<unsigned char>& bytes) {
  write_bytes_atomically(path, bytes, Place::Owned);
}

// The render's error line (or its last line), for the one-line message.
std::string log_summary(const std::string& log) {
  std::ifstream in(log);
  std::string line, error, last;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (error.empty() && line.rfind("vkphong: error: ", 0) == 0) error = line;
  }
  return !error.empty() ? error : last;
}

// Stages the new golden in the run's set (committed with the reports).
void stage_golden(const Case& c, const Image& image, OutputSet& goldens) {
  ExrWriteOptions o;
  o.half = c.half;
  o.attributes = {{"vkphong:case", c.name},
                  {"vkphong:scene", c.scene_as_written},
                  {"vkphong:shading", c.shading.empty() ? "per material" : c.shading},
                  {"vkphong:specular", c.specular.empty() ? "per material" : c.specular},
                  {"vkphong:precision", c.precision.empty() ? "default" : c.precision},
                  {"vkphong:size", c.size}};
  ExrWriteReport report;
  goldens.stage(c.golden, encode_exr(c.golden, image, o, report));
}

// A case's working files: OUT/cases/NAME/ and its paths relative to OUT.
struct CaseFiles {
  fs::path dir;
  std::string rel;  // "cases/NAME/"
  std::string path(const char* name) const { return (dir / name).string(); }
};

void mark_updated(const Case& c, const Image& fresh, OutputSet& goldens, const std::string& was, const std::string& verb,
                  CaseResult& r) {
  stage_golden(c, fresh, goldens);
  r.outcome = Outcome::Updated;
  r.was = was;
  r.message = verb + ": " + c.golden;
}

// Renders the case into new.exr; false (r an error, with the render's line) when the render failed.
bool render_new(const Case& c, const RunOptions& o, const CaseFiles& f, std::chrono::steady_clock::time_point start,
                CaseResult& r) {
  own_folder(f.dir.string());  // OUT/cases/NAME: a link there is replaced, never followed
  clear_case_files(f.dir.string());
  const double timeout = o.timeout_seconds > 0 ? o.timeout_seconds : c.timeout_seconds;
  CaseLog log(f.dir.string());
  const ChildExit child = run_child(o.vkphong, render_arguments(c, f.path("new.exr")), log.fd(), timeout);
  log.finish();
  r.render_log = f.rel + "render.log";
  r.render_seconds = seconds_since(start);
  if (!child.timed_out && child.status == 0) return true;
  r.outcome = Outcome::Error;
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", timeout);
  r.message = child.timed_out ? "render timed out after " + std::string(limit) + " s (killed)"
                              : "render failed (exit " + std::to_string(child.status) + "): " +
                                    log_summary(f.path("render.log"));
  return false;
}

// No golden: written with --update (never with CI=true), else missing.
void no_golden(const Case& c, const RunOptions& o, const Image& fresh, CaseResult& r) {
  if (o.update && !o.no_new_goldens) {
    mark_updated(c, fresh, *o.goldens, "missing", "golden written", r);
    return;
  }
  r.outcome = Outcome::Missing;
  const bool other_renderer = c.golden_choice.level == GoldenLevel::None;
  r.message = "no golden at " + c.golden + (other_renderer ? " (" + c.golden_choice.why + ")" : "") +
              (o.no_new_goldens ? " (CI=true: never written in CI; run --update locally and commit it)"
                                : " (vkphong regress --update writes it)");
}

// What the comparison judged: the golden, the render as compared (masked
// pixels given the golden's values) and the mask (1 = not compared).
struct Judged {
  Image golden, masked;
  const Image* render = nullptr;
  std::vector<unsigned char> ignored;
};

// Reads the golden, writes its preview, compares; an unreadable or
// incomparable golden is an error (with --update: rewritten, false returned).
bool compare_with_golden(const Case& c, const RunOptions& o, const CaseFiles& f, const Image& fresh, Judged& j,
                         CaseResult& r) {
  j.render = &fresh;
  try {
    j.golden = read_exr(c.golden);
    write_owned(f.path("golden.png"), encode_png_preview(f.path("golden.png"), j.golden, 0.0, ToneCurve::Neutral));
    r.golden_png = f.rel + "golden.png";
    if (!c.mask.empty()) {  // masked pixels: the golden's own values, then left out of every figure
      j.ignored = mask_pixels(c.mask, fresh.width, fresh.height);
      j.masked = fresh;  // a copy: --update stages the render as it is
      hide_masked(j.ignored, j.golden, j.masked);
      j.render = &j.masked;
    }
    r.compare = compare_images(j.golden, *j.render, c.thresholds, c.channels);
    if (!j.ignored.empty()) discount_masked(j.ignored, c.thresholds, *r.compare);
  } catch (const Error& e) {
    if (!o.update) throw;
    mark_updated(c, fresh, *o.goldens, std::string("cannot compare: ") + e.what(), "golden rewritten", r);
    return false;
  }
  return true;
}

void write_case_heatmap(const Case& c, const CaseFiles& f, const Judged& j, CaseResult& r) {
  HeatmapOptions heat;
  heat.mark = c.thresholds.fail;
  // The scale reaches at least twice the fail threshold, so that noise below it stays dark.
  heat.scale_max = std::max(heatmap_scale(*r.compare, {}), 2 * c.thresholds.fail);
  r.heatmap_scale = heat.scale_max;
  if (!j.ignored.empty()) heat.ignored = &j.ignored;
  write_owned(f.path("heatmap.png"), encode_heatmap(f.path("heatmap.png"), *r.compare, heat));
  r.heatmap_png = f.rel + "heatmap.png";
}

// idiff's verdict, or FLIP's, or the percentile's (beside FLIP the worse
// decides; alone it replaces idiff's); r.message says which.
Verdict decide(const Case& c, const Judged& j, CaseResult& r) {
  r.message = verdict_line(*r.compare, c.thresholds);
  Verdict verdict = r.compare->verdict;
  if (c.flip) {
    r.flip = compare_flip(j.golden, *j.render, c.flip->settings, c.flip->thresholds);
    if (!j.ignored.empty()) discount_masked(j.ignored, c.flip->thresholds, *r.flip);
    r.flip->error = {};
    r.message = flip_verdict_line(*r.flip, c.flip->thresholds) + " (idiff: " + r.message + ")";
    verdict = r.flip->verdict;
  }
  if (c.percentile) {
    const PercentileResult pr = check_percentile(*r.compare, j.ignored, *c.percentile);
    const std::string line = percentile_verdict_line(pr, *c.percentile);
    verdict = c.flip ? std::max(verdict, pr.verdict) : pr.verdict;
    r.message = c.flip ? line + "; " + r.message : line + " (idiff: " + r.message + ")";
  }
  return verdict;
}

// Renders, compares and judges one case (its files in OUT/cases/NAME/).
void judge_case(const Case& c, const RunOptions& o, const CaseFiles& f, std::chrono::steady_clock::time_point start,
                CaseResult& r) {
  if (!render_new(c, o, f, start, r)) return;
  r.new_exr = f.rel + "new.exr";
  const Image fresh = read_exr(f.path("new.exr"));
  // As render --png shows it: the default tone curve.
  write_owned(f.path("new.png"), encode_png_preview(f.path("new.png"), fresh, 0.0, ToneCurve::Neutral));
  r.new_png = f.rel + "new.png";
  if (!fs::exists(c.golden)) return no_golden(c, o, fresh, r);
  Judged j;
  if (!compare_with_golden(c, o, f, fresh, j, r)) return;
  write_case_heatmap(c, f, j, r);
  switch (decide(c, j, r)) {
    case Verdict::Pass: r.outcome = Outcome::Pass; break;
    case Verdict::Warn: r.outcome = Outcome::Warn; break;
    case Verdict::Fail:
      if (o.update) mark_updated(c, fresh, *o.goldens, r.message, "golden rewritten", r);
      else r.outcome = Outcome::Fail;
      break;
  }
}

CaseResult run_case(const Case& c, const RunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  r.c = &c;
  std::error_code exists_ec;
  if (c.uses_assets && !fs::exists(c.scene, exists_ec)) {
    r.outcome = Outcome::Skipped;
    r.message = "asset not found: " + c.scene + " (set VKPHONG_ASSETS to the assets folder)";
    return r;
  }
  const CaseFiles files{fs::path(o.out_dir) / "cases" / c.name, "cases/" + c.name + "/"};
  try {
    judge_case(c, o, files, start, r);
  } catch (const std::exception& e) {
    r.outcome = Outcome::Error;
    r.message = e.what();
  }
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace

std::vector<CaseResult> run_cases(const Manifest& m, const std::vector<size_t>& selected, const RunOptions& o) {
  std::vector<CaseResult> results(selected.size());
  std::atomic<size_t> next{0};
  std::mutex progress_mutex;
  size_t done = 0, failed = 0;
  auto worker = [&] {
    for (size_t i; (i = next++) < selected.size();) {
      results[i] = run_case(m.cases[selected[i]], o);
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++done;
        failed += is_failure(results[i].outcome) ? 1 : 0;
        std::fprintf(stderr, "\r\033[K[%zu/%zu] %zu failing; %s: %s", done, selected.size(), failed,
                     m.cases[selected[i]].name.c_str(), to_string(results[i].outcome));
        if (done == selected.size()) std::fputc('\n', stderr);
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(o.jobs, int(selected.size())));
  for (int k = 0; k < n; ++k) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  return results;
}

}  // namespace vkphong::regress
