// The bench's measure of skinning on the GPU: a skinned scene drawn as it is
// (shaders/skinning.glsl in every vertex) and as the same mesh in the same pose
// with the host's skinned vertices (no SkinBinding: the pipeline without
// skinning), frames interleaved; the difference in GPU time per vertex-shader
// invocation is the per-vertex cost. Pipeline statistics give the invocations.
#pragma once

#include <optional>
#include <string>

#include "bench/runner.h"
#include "frame/frame_renderer.h"

namespace vkphong::bench {

// The width (pixels; the height keeps the variant's aspect) the bench draws
// skinned and unskinned frames at: small, so that the fragments cost little.
inline constexpr int kSkinningBenchWidth = 64;

// None for a scene without skinned primitives. `settings.shading` is the model drawn.
std::optional<SkinningCost> measure_skinning_cost(FrameRenderer& renderer, const Scene& scene, const RenderSettings& settings,
                                                  const std::string& label, int frames, int warmup);

// "CesiumMan.gltf phong: skinning 3273 vertices costs 12.3 ns per vertex (...)": the bench's note.
std::string describe(const SkinningCost& c);

}  // namespace vkphong::bench
