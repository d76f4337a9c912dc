// Which pipeline draws which draw item, once the pipelines of a frame exist.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>

#include <vulkan/vulkan.h>

#include "frame/gpu_scene.h"
#include "shading/pipeline_variant.h"

namespace vkphong {

// The pipeline of each draw: one per (shading model, BLEND, topology), or per
// (model, BLEND, topology, material) where the pipeline has its material's values baked in
// (Specialization::baked_constants).
class DrawPipelines {
 public:
  void add(const PipelineVariant& v, VkPipeline pipeline) {
    by_kind_[{v.model, v.blend, v.topology, v.baked_material ? int64_t(*v.baked_material) : -1}] = pipeline;
  }
  VkPipeline of(const DrawItem& d) const {  // VK_NULL_HANDLE: none
    auto it = by_kind_.find({d.model, d.blend, d.topology, int64_t(d.material)});
    if (it == by_kind_.end()) it = by_kind_.find({d.model, d.blend, d.topology, -1});
    return it == by_kind_.end() ? VK_NULL_HANDLE : it->second;
  }
  bool uses(ShadingModel m) const {
    return std::any_of(by_kind_.begin(), by_kind_.end(), [&](const auto& e) { return std::get<0>(e.first) == m; });
  }

 private:
  std::map<std::tuple<ShadingModel, bool, Topology, int64_t>, VkPipeline> by_kind_;
};

}  // namespace vkphong
