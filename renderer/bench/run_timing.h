// A run of the bench: one prepared frame per pipeline kind (specialised,
// --uber), drawn warmup + frames times interleaved, and its result (times, the
// last frame's counts and errors, the bytes it wrote, its flops).
#pragma once

#include <string>

#include "bench/references.h"
#include "bench/runner.h"
#include "bench/scene_variants.h"
#include "frame/frame_renderer.h"

namespace vkphong::bench {

// One prepared frame per pipeline kind (specialised, --uber) of `scene` with
// `settings`, their frames interleaved so both see the same machine noise.
// `label`: the run's "shading" (the model's name, or "auto").
void time_frames(FrameRenderer& renderer, const SceneVariant& v, const Scene& scene, const RenderSettings& settings,
                 ShadingModel model, const std::string& label, Camera& camera, const ReferenceImages& references,
                 const BenchOptions& o, BenchReport& report);

// time_frames of the variant's scene with `base` drawn by `model`.
void time_model(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base, ShadingModel model,
                Camera& camera, const ReferenceImages& references, const BenchOptions& o, BenchReport& report);

}  // namespace vkphong::bench
