// OUT/results.json: a regress run written down whole (which manifest, which
// shard, every case as it was run and what came of it), so that --merge can
// rebuild the JUnit file and the report with the writers a run uses, from
// data it has checked, never from a shard's XML or HTML text.
// Format: docs/regression.md, "results.json".
#pragma once

#include <deque>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "regress/runner.h"

namespace vkphong::regress {

struct RunInfo {
  std::string manifest;        // as given on the command line
  size_t manifest_cases = 0;   // cases in the manifest (all shards)
  int shard_index = 0, shard_count = 1;
  bool filtered = false;       // --only: the shard's cases are a subset
  std::string suite;           // the JUnit testsuite name
  double seconds = 0;
};

nlohmann::json results_document(const RunInfo& run, const std::vector<CaseResult>& results);

// A results.json read back: its results point into its cases (a deque: they
// stay put while the deque is moved, not when a LoadedRun is copied).
struct LoadedRun {
  LoadedRun() = default;
  LoadedRun(LoadedRun&&) = default;
  LoadedRun& operator=(LoadedRun&&) = default;
  LoadedRun(const LoadedRun&) = delete;  // a copy's results would point into the original
  RunInfo info;
  std::deque<Case> cases;
  std::vector<CaseResult> results;
};

// Reads and checks `path` (a regular file, at most 64 MiB, nested at most 64
// deep, every key of the expected type). Error(Usage) naming the file and the
// key, e.g. "s0/results.json: cases[2].outcome: expected one of error, ...".
LoadedRun load_results(const std::string& path);

}  // namespace vkphong::regress
