// Runs regression cases: each is rendered by a child `vkphong render` process
// (its own Vulkan device, so -j N needs no shared state and a crash or a
// validation failure stays in its case), then compared with its golden.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "image/atomic_file.h"
#include "image/compare.h"
#include "regress/manifest.h"

namespace vkphong::regress {

enum class Outcome {
  Error,    // the render failed, or the golden could not be read or compared
  Missing,  // no golden
  Fail,     // over the thresholds
  Updated,  // --update rewrote the golden (it was missing or failing)
  Warn,     // within tolerance, with warnings
  Pass,
  Skipped,  // the scene's assets are absent
};
const char* to_string(Outcome o);
// Order in reports: failures first (Error, Missing, Fail), then Updated, Warn, Pass, Skipped.
int report_rank(Outcome o);
bool is_failure(Outcome o);

struct CaseResult {
  const Case* c = nullptr;
  Outcome outcome = Outcome::Error;
  std::string message;                  // one line: why (the verdict line, the render's error, ...)
  std::string was;                      // for Updated: "missing" or the failing verdict line
  std::optional<CompareResult> compare;
  std::optional<FlipComparison> flip;  // the case's "flip" check (its per-pixel map not kept)
  double render_seconds = 0, seconds = 0;
  // Relative to the output folder; empty when not written.
  std::string new_exr, new_png, golden_png, heatmap_png, render_log;
  double heatmap_scale = 0;
  size_t suite = 0;  // which JUnit testsuite it belongs to (RunInfo::suites; a merge: its shard)
};

struct RunOptions {
  std::string vkphong;   // the binary that renders (default: this one)
  std::string out_dir;   // cases/<name>/{new.exr,new.png,golden.png,heatmap.png,render.log}
  int jobs = 1;
  bool update = false;
  bool no_new_goldens = false;  // CI=true: a missing golden stays a failure, even with update
  bool progress = false; // a progress line on stderr
  // With update: the set the new goldens are staged in (declared beforehand;
  // regress commits it with the reports, all or nothing).
  OutputSet* goldens = nullptr;
  double timeout_seconds = 0;  // > 0: overrides every case's timeout (--timeout)
};

std::vector<CaseResult> run_cases(const Manifest& m, const std::vector<size_t>& selected, const RunOptions& o);

// The argument list of the child render (without the binary), for the docs and tests.
std::vector<std::string> render_arguments(const Case& c, const std::string& output);

}  // namespace vkphong::regress
