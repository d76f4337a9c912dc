// A run of the bench: one prepared frame per pipeline kind (specialised,
// --uber), drawn warmup + frames times interleaved, and its result (times, the
// last frame's counts and errors, the bytes it wrote, its flops).
#pragma once

#include <string>
#include <vector>

#include "bench/references.h"
#include "bench/runner.h"
#include "bench/scene_variants.h"
#include "frame/frame_renderer.h"

namespace vkphong::bench {

// One run to time: `scene` drawn with `settings`; `label` is the run's
// "shading" (the model's name, or "auto").
struct TimedRun {
  const Scene* scene = nullptr;
  RenderSettings settings;
  ShadingModel model = ShadingModel::Phong;
  std::string label;
};

// One prepared frame per run and pipeline kind (specialised, --uber), all
// prepared first, then drawn in rounds, a frame of each in turn (each round
// in its own shuffled order), so that every run sees the same machine load: on a
// shared machine a block of one run's frames and a block of another's can be
// 0.7-2.2x apart for the same pipeline. report.runs gets them in `runs` order.
void time_interleaved(FrameRenderer& renderer, const SceneVariant& v, const std::vector<TimedRun>& runs,
                      Camera& camera, const ReferenceImages& references, const BenchOptions& o, BenchReport& report);

// time_interleaved of one run: its pipeline kinds' frames interleaved.
void time_frames(FrameRenderer& renderer, const SceneVariant& v, const Scene& scene, const RenderSettings& settings,
                 ShadingModel model, const std::string& label, Camera& camera, const ReferenceImages& references,
                 const BenchOptions& o, BenchReport& report);

// time_frames of the variant's scene with `base` drawn by `model`.
void time_model(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base, ShadingModel model,
                Camera& camera, const ReferenceImages& references, const BenchOptions& o, BenchReport& report);

}  // namespace vkphong::bench
