#include "bench/auto_run.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace vkphong::bench {
namespace {

// The mean FLIP against Phong in fp64 on the same mesh (the budget's reference).
double flip_vs_phong(const RunResult& r) {
  for (const ErrorStats& e : r.errors)
    if (e.reference == "phong-fp64-mesh") return e.flip_mean;
  return r.errors.empty() ? 1.0 : r.errors[0].flip_mean;
}

// The median over the rounds of a's frame over b's frame of the same round
// (time_interleaved: frame i of every run is drawn in round i).
double paired_median_ratio(const RunResult& a, const RunResult& b) {
  std::vector<double> ratios;
  for (size_t i = 0; i < a.gpu_ms_frames.size() && i < b.gpu_ms_frames.size(); ++i)
    ratios.push_back(a.gpu_ms_frames[i] / std::max(b.gpu_ms_frames[i], 1e-9));
  if (ratios.empty()) return 0;
  std::nth_element(ratios.begin(), ratios.begin() + long(ratios.size() / 2), ratios.end());
  return ratios[ratios.size() / 2];
}

std::string picked_models(const AutoShading& d) {
  std::string picks;
  for (const DrawChoice& c : d.draws)
    if (picks.find(to_string(c.model)) == std::string::npos)
      picks += (picks.empty() ? "" : ",") + std::string(to_string(c.model));
  return picks;
}

}  // namespace

TimedRun AutoRun::timed() const {
  return TimedRun{&scene, settings, settings.shading.value_or(ShadingModel::Phong), "auto"};
}

AutoRun prepare_auto(const SceneVariant& v, const RenderSettings& base, const Camera& camera, const BenchOptions& o) {
  AutoRun a;
  a.scene = v.scene;
  a.decision = decide_auto_shading(a.scene, camera, v.width, v.height, *o.error_budget,
                                   AutoLighting{base.environment != nullptr, base.specular});
  apply_auto_shading(a.scene, a.decision);
  a.settings = base;
  a.settings.shading = uniform_model(a.decision);
  return a;
}

void judge_auto(const AutoRun& run, size_t first, const BenchOptions& o, BenchReport& report) {
  RunResult& a = report.runs.back();
  const double budget = *o.error_budget;
  // The single model within E that auto is slowest against, by the median of
  // the rounds' ratios (each round's frames drawn one after another).
  const RunResult* rival = nullptr;
  double ratio = 0;
  for (size_t i = first; i + 1 < report.runs.size(); ++i) {
    const RunResult& r = report.runs[i];
    if (r.shading == "auto" || flip_vs_phong(r) > budget) continue;
    const double x = paired_median_ratio(a, r);
    if (!rival || x > ratio) rival = &r, ratio = x;
  }
  const double f = flip_vs_phong(a);
  char why[320];
  std::snprintf(why, sizeof why, "FLIP %.3g %s %.3g; GPU time %s", f, f <= budget ? "<=" : ">", budget,
                rival ? "" : "(no single model within the budget)");
  std::string verdict = why;
  bool holds = f <= budget;
  if (rival) {
    std::snprintf(why, sizeof why, "x%.2f %s's (the median of the rounds' ratios; fastest frames %.3f vs %.3f ms, x%.2f)",
                  ratio, rival->shading.c_str(), a.gpu_ms.min, rival->gpu_ms.min,
                  a.gpu_ms.min / std::max(rival->gpu_ms.min, 1e-9));
    verdict += why;
    holds = holds && ratio <= 1.1;
  }
  if (const std::optional<ShadingModel> same = uniform_model(run.decision);
      same && std::find(o.models.begin(), o.models.end(), *same) != o.models.end()) {
    a.auto_same_pipeline_as = to_string(*same);
    verdict += std::string("; every draw picked ") + to_string(*same) + ": the same pipeline as its run";
  }
  a.auto_verdict = (holds ? "holds: " : "fails: ") + verdict + " (picked " + picked_models(run.decision) +
                   ", decided in " + std::to_string(run.decision.decide_ms) + " ms)";
}

}  // namespace vkphong::bench
