// A Specialization as Vulkan takes it: every constant at its constant_id, one
// uint32 each. The graphics pipelines (pipelines.cpp) and reduced-normals'
// compute passes (reduced_normals_pass.cpp) build theirs here; a stage that does
// not declare a constant ignores it.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "shaders/gpu_types.h"
#include "shading/pipeline_variant.h"

namespace vkphong {

class SpecializationInfo {
 public:
  explicit SpecializationInfo(const Specialization& s) {
    for (const Specialization::Constant& c : s.constants()) {
      entries_.push_back({c.id, uint32_t(values_.size() * sizeof(uint32_t)), sizeof(uint32_t)});
      values_.push_back(c.value);
    }
    for (size_t i = 0; i < s.baked_values.size(); ++i) {
      entries_.push_back({gpu::kBakedFirstId + uint32_t(i), uint32_t(values_.size() * sizeof(uint32_t)), sizeof(uint32_t)});
      values_.push_back(s.baked_values[i]);
    }
    info_ = {uint32_t(entries_.size()), entries_.data(), values_.size() * sizeof(uint32_t), values_.data()};
  }
  SpecializationInfo(const SpecializationInfo&) = delete;  // info_ points into this object
  SpecializationInfo& operator=(const SpecializationInfo&) = delete;
  const VkSpecializationInfo* get() const { return &info_; }

 private:
  std::vector<uint32_t> values_;
  std::vector<VkSpecializationMapEntry> entries_;
  VkSpecializationInfo info_{};
};

}  // namespace vkphong
