// One graphics pipeline per variant (shading model x precision x AOV outputs),
// created only when a frame first needs it (a scene pays only for what it
// uses), all sharing one layout: descriptor set 0 (gpu_types.h bindings) and
// the per-draw push constants.
#pragma once

#include <map>
#include <vector>

#include <vulkan/vulkan.h>

#include "scene/scene.h"
#include "shading/pipeline_variant.h"
#include "vk/handle.h"

namespace vkphong {
namespace vk { class Context; }

// The stages that see descriptor set 0, set 1 and the push constants: a shading
// model may add a geometry shader (per-triangle work) to its vertex/fragment pair.
inline constexpr VkShaderStageFlags kGraphicsStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

class PipelineSet {
 public:
  // `cache` (may be VK_NULL_HANDLE) speeds up creation; PipelineSet does not own it.
  // Every pipeline renders with `samples` per pixel into the attachments of
  // shading/attachments.h: `color_format` for the 4-channel ones, `plane_format`
  // (the same precision, one channel) for the planes of the beauty.
  PipelineSet(const vk::Context& ctx, VkFormat color_format, VkFormat plane_format, VkFormat depth_format,
              VkPipelineCache cache, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
  PipelineSet(const PipelineSet&) = delete;
  PipelineSet& operator=(const PipelineSet&) = delete;

  VkPipeline get(const PipelineVariant& variant);  // creates it on first use
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  VkDescriptorSetLayout texture_set_layout() const { return texture_set_layout_; }  // set 1: a material's maps
  int created_count() const;
  double creation_ms() const { return creation_ms_; }  // total time spent creating pipelines
  VkSampleCountFlagBits samples() const { return samples_; }

 private:
  vk::UniquePipeline create(const PipelineVariant& variant) const;

  VkDevice device_;
  VkFormat color_format_, plane_format_, depth_format_;
  VkSampleCountFlagBits samples_;
  VkPipelineCache cache_;
  bool independent_blend_ = false;
  vk::UniqueDescriptorSetLayout set_layout_, texture_set_layout_;
  vk::UniquePipelineLayout layout_;
  std::map<std::vector<uint32_t>, vk::UniquePipeline> pipelines_;  // by PipelineVariant::key()
  double creation_ms_ = 0.0;
};

}  // namespace vkphong
