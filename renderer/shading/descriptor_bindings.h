// Descriptor set 0's bindings as one table: the number the shaders see
// (gpu_types.h's kBinding*), the descriptor type, and what the binding is.
// PipelineSet builds set 0's layout from it, PreparedFrame its pool sizes
// (counted from the rows) and checks that its writes cover every row once;
// reduced-normals' compute passes use a subset of the rows. A new binding is
// a kBinding* constant, a row here, its GLSL declaration and its write.
// tests/descriptor_bindings_test.cpp ties the rows to gpu_types.h and to the
// shaders' declarations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "shaders/gpu_types.h"

namespace vkphong {

struct DescriptorBindingRow {
  uint32_t binding;       // gpu::kBinding*
  VkDescriptorType type;  // one descriptor of this type
  const char* what;
};

// Ordered by binding number.
inline constexpr DescriptorBindingRow kSet0Bindings[] = {
    {gpu::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, "the frame's constants (FrameConstants)"},
    {gpu::kBindingLights, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "every light (Light)"},
    {gpu::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "every material (Material)"},
    {gpu::kBindingFaceNormals, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "per-triangle geometric normals"},
    {gpu::kBindingMaterial, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, "the draw's material, at its dynamic offset"},
    {gpu::kBindingUniformLights, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, "the first kMaxUniformLights lights"},
    {gpu::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "EXT_mesh_gpu_instancing's transforms"},
    {gpu::kBindingEnvironment, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "the environment light's SH and lobes"},
    {gpu::kBindingTiledLights, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, "every light for the tiled lists"},
    {gpu::kBindingLightTiles, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "per-tile light bits"},
    {gpu::kBindingJoints, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "skinning's joint matrices"},
    {gpu::kBindingSkinVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "SkinVertex per smooth-stream vertex"},
    {gpu::kBindingFlatSkinVertices, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "SkinVertex per flat-stream vertex"}};
inline constexpr size_t kSet0BindingCount = sizeof(kSet0Bindings) / sizeof(kSet0Bindings[0]);

// The number of rows of `type`: a descriptor pool's size for that type.
constexpr uint32_t set0_descriptors_of(VkDescriptorType type) {
  uint32_t n = 0;
  for (const DescriptorBindingRow& row : kSet0Bindings) n += row.type == type ? 1 : 0;
  return n;
}

constexpr bool set0_numbers_ascend() {
  for (size_t i = 1; i < kSet0BindingCount; ++i)
    if (kSet0Bindings[i].binding <= kSet0Bindings[i - 1].binding) return false;
  return true;
}
static_assert(set0_numbers_ascend(), "kSet0Bindings: one row per binding number, in ascending order");

// The row of binding number `binding`, or nullptr.
inline const DescriptorBindingRow* set0_row(uint32_t binding) {
  for (const DescriptorBindingRow& row : kSet0Bindings)
    if (row.binding == binding) return &row;
  return nullptr;
}

// Set 0's layout bindings for the rows numbered `numbers` (every row when empty), seen by `stages`.
inline std::vector<VkDescriptorSetLayoutBinding> set0_layout_bindings(VkShaderStageFlags stages,
                                                                      const std::vector<uint32_t>& numbers = {}) {
  std::vector<VkDescriptorSetLayoutBinding> out;
  for (const DescriptorBindingRow& row : kSet0Bindings) {
    bool wanted = numbers.empty();
    for (uint32_t n : numbers) wanted = wanted || n == row.binding;
    if (wanted) out.push_back({row.binding, row.type, 1, stages, nullptr});
  }
  return out;
}

// One pool size per descriptor type of `layout` (a set's bindings), counted from it.
inline std::vector<VkDescriptorPoolSize> pool_sizes_of(const std::vector<VkDescriptorSetLayoutBinding>& layout) {
  std::vector<VkDescriptorPoolSize> sizes;
  for (const VkDescriptorSetLayoutBinding& b : layout) {
    bool counted = false;
    for (VkDescriptorPoolSize& s : sizes)
      if (s.type == b.descriptorType) s.descriptorCount += b.descriptorCount, counted = true;
    if (!counted) sizes.push_back({b.descriptorType, b.descriptorCount});
  }
  return sizes;
}

// Empty when `written` (the binding numbers of a set's writes) names every
// binding of `layout` exactly once and nothing else; otherwise what is wrong.
inline std::string write_coverage_error(const std::vector<VkDescriptorSetLayoutBinding>& layout,
                                        const std::vector<uint32_t>& written) {
  for (const VkDescriptorSetLayoutBinding& b : layout) {
    size_t times = 0;
    for (uint32_t w : written) times += w == b.binding ? 1 : 0;
    if (times != 1) return "binding " + std::to_string(b.binding) + " written " + std::to_string(times) + " times";
  }
  if (written.size() != layout.size()) return "a write names a binding the layout lacks";
  return {};
}

}  // namespace vkphong
