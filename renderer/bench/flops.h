// The bench's estimate of the lighting arithmetic a frame did (docs/bench.md,
// "The limit"): hand-counted flops per evaluation and per light, times the
// evaluations the pipeline statistics counted.
#pragma once

#include <cstddef>
#include <cstdint>

#include "scene/shading_models.h"

namespace vkphong::bench {

// Estimated flops of the lighting per frame (see docs/bench.md, "The limit").
// `gs_primitives`: the triangles fast-phong's geometry shader lit; `lit_pixels`:
// reduced-normals' shade() evaluations (covered pixels less the interpolated ones).
double estimate_flops(ShadingModel model, uint64_t vs_invocations, uint64_t fs_invocations, size_t lights,
                      uint64_t gs_primitives = 0, uint64_t lit_pixels = 0);

}  // namespace vkphong::bench
