// The bench's run of --shading auto at --error-budget E, and its verdict against
// the single models.
#pragma once

#include "bench/references.h"
#include "bench/run_timing.h"
#include "bench/runner.h"
#include "bench/scene_variants.h"
#include "shading/auto_shading.h"

namespace vkphong::bench {

// What the auto run draws: the variant's scene with each draw's model, and
// the decision that gave them (made from `camera`, the references' camera).
struct AutoRun {
  Scene scene;
  RenderSettings settings;
  AutoShading decision;
  TimedRun timed() const;  // label "auto"
};
AutoRun prepare_auto(const SceneVariant& v, const RenderSettings& base, const Camera& camera, const BenchOptions& o);

// The verdict on the auto run (report.runs' last) against the single models'
// runs from report.runs[first]: FLIP <= E and GPU time <= 1.1 x that of
// every single model within E. All of them are timed interleaved
// (time_interleaved), and the time is compared per round: the median over the
// rounds of auto's frame over the model's frame of the same round (frames
// drawn moments apart see the same load; the fastest frames of identical
// pipelines were measured 0.88-1.16x apart, these medians 0.91-1.00x). The
// fastest frames are given too. Where every draw got one model, auto's frame
// is that model's pipeline: the verdict says so (RunResult::auto_same_pipeline_as).
void judge_auto(const AutoRun& a, size_t first, const BenchOptions& o, BenchReport& report);

}  // namespace vkphong::bench
