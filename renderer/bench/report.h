// The bench's JSON (schema in docs/bench.md) and CSV (one row per run).
#pragma once

#include <string>

#include "bench/runner.h"

namespace vkphong::bench {

std::string to_json(const BenchReport& report);
std::string to_csv(const BenchReport& report);
// The human table printed on stdout.
std::string to_table(const BenchReport& report);

}  // namespace vkphong::bench
