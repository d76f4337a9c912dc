// The per-draw lighting values of a pipeline made for one material
// (Specialization::baked_constants): the bits of the frame, material and light
// uniforms in the layout of gpu_types.h's kBaked* (shaders/baked_constants.glsl).
#pragma once

#include <cstdint>
#include <vector>

#include "shaders/gpu_types.h"

namespace vkphong {

// Every baked dword, from id gpu::kBakedFirstId on. The lights are the light
// buffer's first gpu::kBakedLights (with more, the shader reads them all from
// the buffer and ignores these).
std::vector<uint32_t> baked_values(const gpu::FrameConstants& frame, const gpu::Material& material,
                                   const std::vector<gpu::Light>& lights);

}  // namespace vkphong
