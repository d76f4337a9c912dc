// The three reports of a regress run or merge: OUT/results.json, then the
// JUnit file and the HTML report rebuilt from that document read back (as
// --merge reads a shard's), so that both say exactly what results.json
// holds, and a run and a merge share one writer of each.
#pragma once

#include <string>
#include <vector>

#include "image/atomic_file.h"
#include "regress/results_file.h"

namespace vkphong::regress {

struct ReportPaths {
  std::string junit, html, results;
};

// "vkphong regress: tests/goldens/manifest.json (shard 1/4)", "vkphong regress: 4 shards merged".
std::string report_title(const RunInfo& info);

// Stages the three files in `outputs` (declared there beforehand; committed by the caller).
void stage_reports(OutputSet& outputs, const ReportPaths& paths, const RunInfo& info,
                   const std::vector<CaseResult>& results);

}  // namespace vkphong::regress
