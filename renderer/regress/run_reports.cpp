#include "regress/run_reports.h"

#include <cstdio>

#include "regress/html.h"
#include "regress/junit.h"

namespace vkphong::regress {
namespace {

void stage_text(OutputSet& outputs, const std::string& path, const std::string& text) {
  outputs.stage(path, std::vector<unsigned char>(text.begin(), text.end()));
}

// The summary's note: the time taken (a merge: its longest shard's) and the device.
std::string report_note(const RunInfo& info) {
  char time[96];
  if (info.merged_shards)
    std::snprintf(time, sizeof time, "%zu shards, the longest %.1f s", info.merged_shards, info.seconds);
  else
    std::snprintf(time, sizeof time, "%.1f s", info.seconds);
  const std::string device = info.device.known() ? info.device.text() : "unknown (" + info.device.note + ")";
  return std::string(time) + "; goldens chosen for the device " + device;
}

// One JUnit testsuite per RunInfo suite, each with its cases in order.
std::string junit_of(const LoadedRun& run) {
  std::vector<SuiteInfo> names = run.info.suites;
  if (names.empty()) names.push_back({run.info.suite, run.info.seconds});
  std::vector<std::vector<CaseResult>> grouped(names.size());
  for (const CaseResult& r : run.results) grouped[r.suite].push_back(r);
  std::vector<JunitSuite> suites;
  for (size_t i = 0; i < names.size(); ++i) suites.push_back({names[i].name, &grouped[i], names[i].seconds});
  return junit_xml(suites);
}

}  // namespace

std::string report_title(const RunInfo& info) {
  if (info.merged_shards) return "vkphong regress: " + std::to_string(info.merged_shards) + " shards merged";
  const bool sharded = info.shard_count > 1;
  return "vkphong regress: " + info.manifest +
         (sharded ? " (shard " + std::to_string(info.shard_index) + "/" + std::to_string(info.shard_count) + ")" : "");
}

void stage_reports(OutputSet& outputs, const ReportPaths& paths, const RunInfo& info,
                   const std::vector<CaseResult>& results) {
  const nlohmann::json document = results_document(info, results);
  stage_text(outputs, paths.results, document.dump(2) + "\n");
  const LoadedRun run = read_results(document, paths.results);
  stage_text(outputs, paths.junit, junit_of(run));
  stage_text(outputs, paths.html, html_report(report_title(run.info), run.results, report_note(run.info)));
}

}  // namespace vkphong::regress
