// The cost model fitted to the bench's runs, per shading model (cost_model.h).
#pragma once

#include <vector>

#include "bench/runner.h"

namespace vkphong::bench {

// The fits of the report's runs, per shading model (needs >= 4 runs of a model).
std::vector<BenchReport::Fit> fit_runs(const std::vector<RunResult>& runs);

}  // namespace vkphong::bench
