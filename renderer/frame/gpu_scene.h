// A Scene uploaded for drawing: vertex streams (only those of the shading
// models in use), materials, lights, face normals, and one draw per primitive.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "frame/gpu_textures.h"
#include "shaders/gpu_types.h"
#include "scene/primitive_shading.h"  // shading_of, which picks each draw's model
#include "scene/scene.h"
#include "vk/buffer.h"

namespace vkphong {

struct DrawItem {
  ShadingModel model;
  uint32_t material;
  bool double_sided;
  uint32_t first_index;      // into the index buffer
  uint32_t index_count;
  int32_t vertex_offset;     // into the vertex stream of its model (GpuScene::vertices_of)
  uint32_t first_triangle;   // into the face-normal buffer
  bool blend = false;        // alphaMode BLEND: drawn after the opaque draws, back to front
  glm::dvec3 center{0.0};    // of the primitive's bounding box (the BLEND sort key's point; instanced: their mean)
  Topology topology = Topology::Triangles;
  uint32_t first_instance = 0;  // into the instance buffer (firstInstance: gl_InstanceIndex counts from it)
  uint32_t instance_count = 1;
};

// The GPU layouts of one light and one material (gpu_types.h), as the buffers hold them.
gpu::Light gpu_light(const Light& l);
gpu::Material gpu_material(const Material& m);

class GpuScene {
 public:
  // `textures`: the scene's textures already on the device (an earlier frame
  // of the same source, Scene::textures_id, or FrameRenderer::take_textures),
  // else uploaded here.
  GpuScene(const vk::Context& ctx, const Scene& scene, std::optional<ShadingModel> override_model,
           std::shared_ptr<const GpuTextures> textures = nullptr);

  const std::vector<DrawItem>& draws() const { return draws_; }
  const vk::Buffer& smooth_vertices() const { return smooth_vertices_; }  // SmoothVertex
  const vk::Buffer& flat_vertices() const { return flat_vertices_; }      // FlatVertex, flat's draws'
  // The stream a draw's model reads (its vertex_offset's).
  const vk::Buffer& vertices_of(const DrawItem& d) const;
  const vk::Buffer& indices() const { return indices_; }
  const vk::Buffer& face_normals() const { return face_normals_; }
  const vk::Buffer& instances() const { return instances_; }  // gpu::Instance; [0] the identity
  const vk::Buffer& materials() const { return materials_; }
  // The materials again, one per `uniform_material_stride()` bytes (the
  // device's uniform offset alignment): the per-draw uniform block's dynamic offset.
  const vk::Buffer& uniform_materials() const { return uniform_materials_; }
  uint32_t uniform_material_stride() const { return uniform_material_stride_; }
  const vk::Buffer& lights() const { return lights_; }
  uint32_t light_count() const { return light_count_; }
  // What the uniform buffers hold, on the host: baked constants are made from it.
  const std::vector<gpu::Material>& gpu_materials() const { return gpu_materials_; }
  const std::vector<gpu::Light>& gpu_lights() const { return gpu_lights_; }  // light_count() of them
  const GpuTextures& textures() const { return *textures_; }
  const std::shared_ptr<const GpuTextures>& shared_textures() const { return textures_; }
  // Skinning (frame/gpu_skin.h): the joint matrices, and a SkinVertex per
  // vertex of the smooth and the flat stream (one unread entry each when no
  // primitive is skinned). Skinned primitives' vertices in the streams are their bind pose.
  const vk::Buffer& joints() const { return joints_; }
  const vk::Buffer& skin_vertices() const { return skin_vertices_; }
  const vk::Buffer& flat_skin_vertices() const { return flat_skin_vertices_; }

 private:
  std::vector<DrawItem> draws_;
  vk::Buffer smooth_vertices_, flat_vertices_, indices_, face_normals_, materials_, uniform_materials_, lights_, instances_;
  vk::Buffer joints_, skin_vertices_, flat_skin_vertices_;
  uint32_t uniform_material_stride_ = 0;
  uint32_t light_count_ = 0;
  std::vector<gpu::Material> gpu_materials_;
  std::vector<gpu::Light> gpu_lights_;
  std::shared_ptr<const GpuTextures> textures_;
};

}  // namespace vkphong
