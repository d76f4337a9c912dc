// Records a frame's draws into a command buffer, binding only what changes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include "frame/draw_pipelines.h"
#include "frame/gpu_scene.h"

namespace vkphong {

// Binds pipelines and records draws, rebinding set 0 (at the material's
// dynamic offset) and set 1 (the material's maps) only when they change.
class DrawRecorder {
 public:
  DrawRecorder(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuScene& scene, VkDescriptorSet set,
               const std::vector<VkDescriptorSet>& texture_sets, const std::vector<uint32_t>& material_set)
      : cmd_(cmd), layout_(layout), scene_(scene), set_(set), texture_sets_(texture_sets), material_set_(material_set) {}

  // Draws d with its pipeline, bound (with the vertex and index buffers) when it changes.
  void draw(const DrawPipelines& pipelines, const DrawItem& d);

  // Opaque and MASK draws first, grouped by shading model (`skip`: drawn
  // already, into the deferred G-buffer); then BLEND draws, back to front by the
  // distance of their bounding-box centre from the eye (ties keep file order).
  void forward_draws(const DrawPipelines& pipelines, std::optional<ShadingModel> skip, const glm::dvec3& eye);

 private:
  VkCommandBuffer cmd_;
  VkPipelineLayout layout_;
  const GpuScene& scene_;
  VkDescriptorSet set_;
  const std::vector<VkDescriptorSet>& texture_sets_;
  const std::vector<uint32_t>& material_set_;
  VkPipeline bound_pipeline_ = VK_NULL_HANDLE;
  VkBuffer bound_vertices_ = VK_NULL_HANDLE;
  bool index_buffer_bound_ = false;
  VkDescriptorSet bound_texture_ = VK_NULL_HANDLE;
  int64_t bound_material_ = -1;
};

}  // namespace vkphong
