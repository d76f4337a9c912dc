#include "bench/run_fits.h"

#include <string>

#include "bench/cost_model.h"

namespace vkphong::bench {

std::vector<BenchReport::Fit> fit_runs(const std::vector<RunResult>& runs) {
  std::vector<BenchReport::Fit> fits;
  for (ShadingModel m : kAllShadingModels) {
    const std::string model = to_string(m);
    std::vector<CostSample> samples;
    for (const auto& r : runs)
      if (r.shading == model && r.pipeline != "uber")  // the cost model is of the specialised pipelines
        samples.push_back({r.gpu_ms.median, double(r.vs_invocations), double(r.fs_invocations), double(r.lights)});
    for (bool extended : {false, true}) {
      if (samples.size() < (extended ? 5u : 4u)) continue;
      if (auto f = fit_cost_model(samples, extended)) fits.push_back({model, *f});
    }
  }
  return fits;
}

}  // namespace vkphong::bench
