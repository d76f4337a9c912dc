// vkphong regress --merge OUT DIR...: the output folders of a sharded run's
// jobs (each written by `vkphong regress --shard I/N`, holding junit.xml,
// report.html, results.json and the images) merged into OUT: one junit.xml
// (one <testsuite> per shard, totals summed), one report.html (every case,
// failures first, passes collapsed; its images copied to OUT/shard-K/) and one
// results.json. A case that two folders both ran is an error: shards must not
// overlap.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vkphong::regress {

struct MergeSummary {
  size_t cases = 0, failures = 0;
};

// Prints each failing case and a summary line on stdout, like a regress run.
MergeSummary merge_shard_outputs(const std::string& out, const std::vector<std::string>& dirs);

}  // namespace vkphong::regress
