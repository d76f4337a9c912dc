// The bench's run of --shading auto at --error-budget E, and its verdict against
// the single models.
#pragma once

#include "bench/references.h"
#include "bench/runner.h"
#include "bench/scene_variants.h"
#include "frame/frame_renderer.h"

namespace vkphong::bench {

// --shading auto at the budget, timed as the models were, and its verdict:
// FLIP <= E and GPU time <= 1.1 x that of the fastest single model within E
// (the variant's runs just before it). GPU time here is the fastest of the
// timed frames: on a shared machine other processes only ever add time, and
// medians of identical frames (auto = Phong) were measured 1.3x apart.
// The variant's single-model runs are the last o.models x o.uber_modes of report.runs.
void time_auto(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base, Camera& camera,
               const ReferenceImages& references, const BenchOptions& o, BenchReport& report);

}  // namespace vkphong::bench
