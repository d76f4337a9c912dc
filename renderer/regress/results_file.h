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

#include "regress/device_goldens.h"
#include "regress/runner.h"

namespace vkphong::regress {

// One JUnit testsuite of the run: a run has one, a merge one per shard.
struct SuiteInfo {
  std::string name;
  double seconds = 0;
};

struct RunInfo {
  std::string manifest;        // as given on the command line
  size_t manifest_cases = 0;   // cases in the manifest (all shards)
  int shard_index = 0, shard_count = 1;
  bool filtered = false;       // --only: the shard's cases are a subset
  std::string suite;           // the JUnit testsuite name
  double seconds = 0;
  DeviceKey device;            // what the goldens were chosen for (a merge: the first shard's)
  size_t merged_shards = 0;    // 0: a run; K: a merge of K shards
  std::vector<SuiteInfo> suites;  // CaseResult::suite indexes these; empty: one, {suite, seconds}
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

// The same, from a document already parsed (`label` names it in errors).
LoadedRun read_results(const nlohmann::json& root, const std::string& label);

// Reads and checks `path` (a regular file, at most 64 MiB, nested at most 64
// deep, every key of the expected type). Error(Usage) naming the file and the
// key, e.g. "s0/results.json: cases[2].outcome: expected one of error, ...".
LoadedRun load_results(const std::string& path);

}  // namespace vkphong::regress
