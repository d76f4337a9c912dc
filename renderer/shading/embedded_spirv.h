#pragma once
// The SPIR-V compiled at build time from shaders/ (every shader in every
// precision x AOV permutation, CMakeLists.txt). The generated table is included
// by embedded_spirv.cpp only: its arrays exist once in the binary, and no inline
// variable refers to a different translation unit's internal arrays.
#include <cstddef>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "shading/pipeline_variant.h"
#include "vk/handle.h"

namespace vkphong {

struct Spirv {
  const uint32_t* code;
  size_t bytes;
};

// The module compiled from shaders/`file` (e.g. "phong.frag"); fails (a device
// error: the build is incomplete) when there is none.
Spirv embedded_spirv(const char* file, Precision precision, bool aov);

vk::UniqueShaderModule create_shader_module(VkDevice device, const Spirv& spirv);

}  // namespace vkphong
