// PreparedFrame's descriptor sets: set 0 (the frame's buffers, one row each
// of shading/descriptor_bindings.h) and set 1 per distinct combination of
// material maps.
#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <string>

#include "frame/environment_pass.h"
#include "frame/gpu_scene.h"
#include "frame/gpu_textures.h"
#include "frame/prepared_frame.h"
#include "frame/tiled_lighting.h"
#include "shaders/gpu_types.h"
#include "shading/descriptor_bindings.h"
#include "shading/pipelines.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {

void PreparedFrame::create_descriptors(VkDescriptorSetLayout set_layout, VkDescriptorSetLayout texture_set_layout) {
  const auto& textures = gpu_scene_->textures().descriptors();
  const uint32_t texture_count = uint32_t(textures.size());
  const uint32_t material_sets = uint32_t(std::max<size_t>(materials_maps_.size(), 1));  // at most one per material
  // Set 0's sizes counted from its rows (shading/descriptor_bindings.h), then set 1's maps.
  const std::vector<VkDescriptorSetLayoutBinding> set0 = set0_layout_bindings(kGraphicsStages);
  std::vector<VkDescriptorPoolSize> sizes = pool_sizes_of(set0);
  sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, material_sets * gpu::kMapCount});
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1 + material_sets;
  dpi.poolSizeCount = uint32_t(sizes.size());
  dpi.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(ctx_.device(), &dpi, nullptr, descriptor_pool_.put({ctx_.device()})));
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = descriptor_pool_;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &set_layout;
  VK_CHECK(vkAllocateDescriptorSets(ctx_.device(), &dsai, &set_));
  // The buffer behind each of set 0's bindings (the row's type comes from the table).
  struct Set0Buffer {
    uint32_t binding;
    VkDescriptorBufferInfo buffer;
  };
  const Set0Buffer buffers[] = {
      {gpu::kBindingFrame, {frame_constants_.handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingLights, {gpu_scene_->lights().handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingMaterials, {gpu_scene_->materials().handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingFaceNormals, {gpu_scene_->face_normals().handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingInstances, {gpu_scene_->instances().handle(), 0, VK_WHOLE_SIZE}},
      // One material, at the draw's dynamic offset.
      {gpu::kBindingMaterial, {gpu_scene_->uniform_materials().handle(), 0, sizeof(gpu::Material)}},
      // The first kMaxUniformLights lights (the buffer holds at least that many).
      {gpu::kBindingUniformLights, {gpu_scene_->lights().handle(), 0, gpu::kMaxUniformLights * sizeof(gpu::Light)}},
      {gpu::kBindingEnvironment, {environment_->buffer(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingTiledLights, {tiled_->lights(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingLightTiles, {tiled_->bits(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingJoints, {gpu_scene_->joints().handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingSkinVertices, {gpu_scene_->skin_vertices().handle(), 0, VK_WHOLE_SIZE}},
      {gpu::kBindingFlatSkinVertices, {gpu_scene_->flat_skin_vertices().handle(), 0, VK_WHOLE_SIZE}}};
  std::vector<VkWriteDescriptorSet> writes;
  std::vector<uint32_t> written;
  for (const Set0Buffer& b : buffers) {
    const DescriptorBindingRow* row = set0_row(b.binding);
    if (!row) throw std::logic_error("set 0 has no binding " + std::to_string(b.binding));
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set_;
    w.dstBinding = b.binding;
    w.descriptorCount = 1;
    w.descriptorType = row->type;
    w.pBufferInfo = &b.buffer;
    writes.push_back(w);
    written.push_back(b.binding);
  }
  // Every row written exactly once: an unwritten binding is a validation error only when a shader reads it.
  if (const std::string e = write_coverage_error(set0, written); !e.empty()) throw std::logic_error("set 0: " + e);
  vkUpdateDescriptorSets(ctx_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  // Set 1: one per distinct combination of maps (materials sharing their
  // textures share a set), each slot its texture or the white one (last).
  const uint32_t white = texture_count - 1;
  std::map<std::array<uint32_t, gpu::kMapCount>, uint32_t> set_of;
  std::vector<std::array<uint32_t, gpu::kMapCount>> combos;
  for (const auto& maps : materials_maps_) {
    std::array<uint32_t, gpu::kMapCount> key;
    for (uint32_t s = 0; s < gpu::kMapCount; ++s) key[s] = maps[s] >= 0 ? uint32_t(maps[s]) : white;
    auto [it, added] = set_of.emplace(key, uint32_t(combos.size()));
    if (added) combos.push_back(key);
    material_set_.push_back(it->second);
  }
  texture_sets_.resize(combos.size());
  if (!combos.empty()) {
    std::vector<VkDescriptorSetLayout> layouts(combos.size(), texture_set_layout);
    dsai.descriptorSetCount = uint32_t(combos.size());
    dsai.pSetLayouts = layouts.data();
    VK_CHECK(vkAllocateDescriptorSets(ctx_.device(), &dsai, texture_sets_.data()));
  }
  std::vector<VkWriteDescriptorSet> tw;
  for (size_t c = 0; c < combos.size(); ++c)
    for (uint32_t s = 0; s < gpu::kMapCount; ++s) {
      VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = texture_sets_[c];
      w.dstBinding = gpu::kBindingMaps + s;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      w.pImageInfo = &textures[combos[c][s]];
      tw.push_back(w);
    }
  vkUpdateDescriptorSets(ctx_.device(), uint32_t(tw.size()), tw.data(), 0, nullptr);
}

}  // namespace vkphong
