#include "bench/auto_run.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "bench/run_timing.h"
#include "shading/auto_shading.h"

namespace vkphong::bench {
namespace {

// The mean FLIP against Phong in fp64 on the same mesh (the budget's reference).
double flip_vs_phong(const RunResult& r) {
  for (const ErrorStats& e : r.errors)
    if (e.reference == "phong-fp64-mesh") return e.flip_mean;
  return r.errors.empty() ? 1.0 : r.errors[0].flip_mean;
}

}  // namespace

void time_auto(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base, Camera& camera,
               const ReferenceImages& references, const BenchOptions& o, BenchReport& report) {
  const size_t first = report.runs.size() - o.models.size() * o.uber_modes.size();
  Scene scene = v.scene;
  const AutoShading d = decide_auto_shading(scene, camera, v.width, v.height, *o.error_budget,
                                            AutoLighting{base.environment != nullptr, base.specular});
  apply_auto_shading(scene, d);
  RenderSettings settings = base;
  settings.shading = uniform_model(d);
  time_frames(renderer, v, scene, settings, settings.shading.value_or(ShadingModel::Phong), "auto", camera, references, o,
              report);
  RunResult& a = report.runs.back();
  const double budget = *o.error_budget;
  const RunResult* fastest = nullptr;
  for (size_t i = first; i + 1 < report.runs.size(); ++i)
    if (flip_vs_phong(report.runs[i]) <= budget && (!fastest || report.runs[i].gpu_ms.min < fastest->gpu_ms.min))
      fastest = &report.runs[i];
  const double f = flip_vs_phong(a);
  char why[256];
  std::snprintf(why, sizeof why, "FLIP %.3g %s %.3g; fastest frame %.3f ms vs %s", f, f <= budget ? "<=" : ">", budget,
                a.gpu_ms.min, fastest ? "" : "no single model within the budget");
  std::string verdict = why;
  bool holds = f <= budget;
  if (fastest) {
    std::snprintf(why, sizeof why, "%s's %.3f ms (x%.2f)", fastest->shading.c_str(), fastest->gpu_ms.min,
                  a.gpu_ms.min / std::max(fastest->gpu_ms.min, 1e-9));
    verdict += why;
    holds = holds && a.gpu_ms.min <= 1.1 * fastest->gpu_ms.min;
  }
  std::string picks;
  for (const DrawChoice& c : d.draws)
    if (picks.find(to_string(c.model)) == std::string::npos) picks += (picks.empty() ? "" : ",") + std::string(to_string(c.model));
  a.auto_verdict = (holds ? "holds: " : "fails: ") + verdict + " (picked " + picks + ", decided in " +
                   std::to_string(d.decide_ms) + " ms)";
}

}  // namespace vkphong::bench
