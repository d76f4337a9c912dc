#include "frame/draw_recorder.h"

#include <algorithm>

#include "shaders/gpu_types.h"
#include "shading/pipelines.h"

namespace vkphong {

void DrawRecorder::draw(const DrawPipelines& pipelines, const DrawItem& d) {
  const VkPipeline pipeline = pipelines.of(d);
  if (pipeline != bound_pipeline_) {
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    bound_pipeline_ = pipeline;
  }
  const VkBuffer vertices = scene_.vertices_of(d).handle();
  if (vertices != bound_vertices_) {
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd_, 0, 1, &vertices, &offset);
    bound_vertices_ = vertices;
  }
  if (!index_buffer_bound_) {
    vkCmdBindIndexBuffer(cmd_, scene_.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
    index_buffer_bound_ = true;
  }
  if (int64_t(d.material) != bound_material_) {  // set 0 again, at the material's dynamic offset
    const uint32_t offset = d.material * scene_.uniform_material_stride();
    vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 1, &offset);
    bound_material_ = d.material;
  }
  VkDescriptorSet ts = texture_sets_[material_set_[d.material]];
  if (ts != bound_texture_) {
    vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, gpu::kSetTexture, 1, &ts, 0, nullptr);
    bound_texture_ = ts;
  }
  vkCmdSetCullMode(cmd_, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
  gpu::DrawConstants dc{d.material, d.first_triangle};
  vkCmdPushConstants(cmd_, layout_, kGraphicsStages, 0, sizeof(dc), &dc);
  vkCmdDrawIndexed(cmd_, d.index_count, d.instance_count, d.first_index, d.vertex_offset, d.first_instance);
}

void DrawRecorder::forward_draws(const DrawPipelines& pipelines, std::optional<ShadingModel> skip, const glm::dvec3& eye) {
  for (ShadingModel m : kAllShadingModels) {
    if (skip == m) continue;
    for (const DrawItem& d : scene_.draws())
      if (d.model == m && !d.blend) draw(pipelines, d);
  }
  std::vector<const DrawItem*> blended;
  for (const DrawItem& d : scene_.draws())
    if (d.blend) blended.push_back(&d);
  std::stable_sort(blended.begin(), blended.end(), [&](const DrawItem* a, const DrawItem* b) {
    return glm::distance(a->center, eye) > glm::distance(b->center, eye);
  });
  for (const DrawItem* d : blended) draw(pipelines, *d);
}

}  // namespace vkphong
