#include "frame/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "frame/gpu_skin.h"
#include "frame/texel_uses.h"
#include "scene/normals.h"
#include "scene/provoking_layout.h"
#include "shaders/gpu_types.h"
#include "shading/vertex_formats.h"
#include "vk/context.h"

namespace vkphong {
namespace {

gpu::Material to_gpu(const Material& m) {
  gpu::Material g{};
  g.ambient = glm::vec4(glm::vec3(m.ambient), 0.0f);
  g.diffuse = glm::vec4(glm::vec3(m.diffuse), float(m.opacity));
  g.specular = glm::vec4(glm::vec3(m.specular), float(m.shininess));
  g.emission = glm::vec4(glm::vec3(m.emission), float(m.ambient_per_specular));
  g.transmission = glm::vec4(glm::vec3(m.transmission), float(m.transmission_exponent));
  g.refraction = glm::vec4(float(m.eta2 / m.eta1), glm::vec3(m.specular_tinted));
  const uint32_t shade = m.unlit ? gpu::kShadeUnlit
                         : m.lit ? gpu::kShadeLit
                                 : m.vertex_colored_emission ? gpu::kShadeColoredEmission : gpu::kShadeConstant;
  g.flags = glm::uvec4(uint32_t(m.specular_model), shade, m.double_sided ? 1u : 0u,
                       m.schlick_weight ? 1u : 0u);
  g.ambient.w = float(m.alpha_cutoff);
  const uint32_t alpha = m.alpha_mode == AlphaMode::Mask    ? gpu::kAlphaMask
                         : m.alpha_mode == AlphaMode::Blend ? gpu::kAlphaBlend
                                                            : gpu::kAlphaOpaque;
  const TextureRef& base = m.map(MapSlot::Base);
  g.texture = glm::uvec4(base.present() ? uint32_t(base.texture) : gpu::kNoTexture, alpha, 0u, 0u);
  uint32_t present = 0, second_set = 0;
  static_assert(gpu::kMapCount == kMapSlotCount && sizeof(gpu::Material::uv_rows) == 2 * kMapSlotCount * sizeof(glm::vec4),
                "shaders/gpu_types.h's kMapCount: one per row of kMapSlots");
  for (int s = 0; s < kMapSlotCount; ++s) {
    const TextureRef& ref = m.maps[s];
    if (ref.present()) present |= 1u << s;
    if (ref.texcoord == 1) second_set |= 1u << s;
    const glm::dmat3& t = ref.uv_transform;  // column-major: t[column][row]
    g.uv_rows[2 * s] = glm::vec4(float(t[0][0]), float(t[1][0]), float(t[2][0]), 0.0f);
    g.uv_rows[2 * s + 1] = glm::vec4(float(t[0][1]), float(t[1][1]), float(t[2][1]), 0.0f);
  }
  const uint32_t model = m.texel_model == TexelModel::MetallicRoughness    ? gpu::kTexelMetallicRoughness
                         : m.texel_model == TexelModel::SpecularGlossiness ? gpu::kTexelSpecularGlossiness
                                                                           : gpu::kTexelFactors;
  g.maps = glm::uvec4(present, second_set, model, 0u);
  const bool sg = m.texel_model == TexelModel::SpecularGlossiness;
  g.pbr_colour = glm::vec4(glm::vec3(m.pbr_colour), float(sg ? m.glossiness : m.metallic));
  g.pbr_specular = glm::vec4(glm::vec3(m.pbr_specular), float(m.roughness));
  g.map_params = glm::vec4(float(m.occlusion_strength), float(m.normal_scale), 0.0f, 0.0f);
  return g;
}

gpu::Light to_gpu(const Light& l) {
  gpu::Light g{};
  const uint32_t type = light_type_info(l.type).gpu_tag;
  g.position = glm::vec4(glm::vec3(l.position), 1.0f);
  g.direction = glm::vec4(glm::vec3(l.direction), float(l.range));
  g.intensity = glm::vec4(glm::vec3(l.intensity), float(l.spot_exponent.value_or(0.0)));
  g.attenuation = glm::vec4(glm::vec3(l.attenuation), 0.0f);
  g.cone = glm::vec4(float(std::cos(l.inner_cone_angle)), float(std::cos(l.outer_cone_angle)), 0.0f, 0.0f);
  g.kind = glm::uvec4(type, l.custom_attenuation ? 1u : 0u, l.spot_exponent ? 1u : 0u, 0u);
  return g;
}

// The instance's placement on the GPU: its matrix and the cofactor matrix of
// its 3x3 part with det's sign (the inverse transpose times |det|, so that a
// zero scale along one axis still leaves the other normals their direction).
gpu::Instance to_gpu_instance(const glm::dmat4& m) {
  const glm::dmat3 a(m);
  glm::dmat3 cofactor;
  cofactor[0] = glm::cross(a[1], a[2]);
  cofactor[1] = glm::cross(a[2], a[0]);
  cofactor[2] = glm::cross(a[0], a[1]);
  if (glm::determinant(a) < 0.0) cofactor = -cofactor;
  return {glm::mat4(m), glm::mat4(glm::mat3(cofactor))};
}

// The mean of the instances' bounding-box centres (the BLEND sort key's point).
glm::dvec3 instances_center(const Primitive& p, const glm::dvec3& local_center) {
  glm::dvec3 sum(0.0);
  for (const glm::dmat4& m : p.instances) sum += glm::dvec3(m * glm::dvec4(local_center, 1.0));
  return sum / double(p.instances.size());
}

glm::vec4 color_at(const Primitive& p, uint32_t i) { return p.colors.empty() ? glm::vec4(1.0f) : p.colors[i]; }
glm::vec4 uv_at(const Primitive& p, uint32_t i) {
  const glm::vec2 a = p.texcoords[0].empty() ? glm::vec2(0.0f) : p.texcoords[0][i];
  const glm::vec2 b = p.texcoords[1].empty() ? glm::vec2(0.0f) : p.texcoords[1][i];
  return {a, b};
}
glm::vec4 tangent_at(const Primitive& p, uint32_t i) { return p.tangents.empty() ? glm::vec4(0.0f) : p.tangents[i]; }

}  // namespace

gpu::Light gpu_light(const Light& l) { return to_gpu(l); }
gpu::Material gpu_material(const Material& m) { return to_gpu(m); }

const vk::Buffer& GpuScene::vertices_of(const DrawItem& d) const {
  return shading_model_info(d.model).per_triangle_inputs ? flat_vertices_ : smooth_vertices_;
}

// The host-side streams the scene's draws are built into, uploaded by GpuScene::upload.
struct GpuSceneStreams {
  std::vector<SmoothVertex> smooth;
  std::vector<FlatVertex> flat;
  std::vector<uint32_t> indices;
  std::vector<glm::vec4> face_normals;
  std::vector<gpu::Instance> instances = {to_gpu_instance(glm::dmat4(1.0))};
  bool skinning = false;
  std::vector<gpu::SkinVertex> smooth_skin, flat_skin;  // parallel to smooth and flat when skinning
};

namespace {

// A primitive's draw but for its vertices and indices; its instances and face
// normals appended to the streams.
DrawItem draw_item_of(const Scene& scene, const Primitive& p, std::optional<ShadingModel> override_model,
                      GpuSceneStreams& streams) {
  DrawItem d{};
  d.topology = p.topology;
  if (!p.instances.empty()) {
    d.first_instance = uint32_t(streams.instances.size());
    d.instance_count = uint32_t(p.instances.size());
    for (const glm::dmat4& m : p.instances) streams.instances.push_back(to_gpu_instance(m));
  }
  d.model = shading_of(scene, p, override_model);
  d.material = p.material;
  d.double_sided = scene.materials[p.material].double_sided;
  d.blend = scene.materials[p.material].alpha_mode == AlphaMode::Blend;
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& v : p.positions) {
    lo = glm::min(lo, glm::dvec3(v));
    hi = glm::max(hi, glm::dvec3(v));
  }
  if (!p.positions.empty()) d.center = (lo + hi) * 0.5;
  if (!p.instances.empty()) d.center = instances_center(p, d.center);
  d.first_triangle = uint32_t(streams.face_normals.size());
  for (size_t t = 0; t < p.triangle_count(); ++t) streams.face_normals.emplace_back(triangle_normal(p, t), 0.0f);
  d.first_index = uint32_t(streams.indices.size());
  d.index_count = uint32_t(p.indices.size());
  return d;
}

// Flat: its own stream, each triangle's values on the vertex that provokes it.
void append_flat_vertices(const Primitive& p, DrawItem& d, GpuSceneStreams& s) {
  const ProvokingLayout layout = provoking_layout(p.indices, uint32_t(p.positions.size()));
  d.vertex_offset = int32_t(s.flat.size());
  for (size_t i = 0; i < layout.source_vertex.size(); ++i) {
    const uint32_t* tri = &p.indices[3 * size_t(layout.triangle[i])];
    const glm::vec3 centroid = (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]) / 3.0f;
    const glm::vec4 color = (color_at(p, tri[0]) + color_at(p, tri[1]) + color_at(p, tri[2])) / 3.0f;
    const glm::vec4 uv = (uv_at(p, tri[0]) + uv_at(p, tri[1]) + uv_at(p, tri[2])) / 3.0f;
    const uint32_t source = layout.source_vertex[i];
    s.flat.push_back({p.skin ? p.skin->positions[source] : p.positions[source],
                      glm::vec3(s.face_normals[d.first_triangle + layout.triangle[i]]), color, uv, centroid});
    if (!s.skinning) continue;
    const uint32_t* corner = &layout.indices[3 * size_t(layout.triangle[i])];
    const glm::uvec4 corners = glm::uvec4(corner[0], corner[1], corner[2], 0u) + uint32_t(d.vertex_offset);
    s.flat_skin.push_back(p.skin ? skin_vertex(*p.skin, source, corners) : unskinned_vertex(p.positions[source], corners));
  }
  s.indices.insert(s.indices.end(), layout.indices.begin(), layout.indices.end());
}

// Every other model draws the shared, indexed vertices.
void append_smooth_vertices(const Primitive& p, DrawItem& d, GpuSceneStreams& s) {
  d.vertex_offset = int32_t(s.smooth.size());
  for (size_t i = 0; i < p.positions.size(); ++i) {
    const uint32_t v = uint32_t(i);
    if (p.skin)  // the bind pose, skinned by the vertex stage
      s.smooth.push_back({p.skin->positions[i], p.skin->normals[i], color_at(p, v), uv_at(p, v),
                          p.skin->tangents.empty() ? glm::vec4(0.0f) : p.skin->tangents[i]});
    else
      s.smooth.push_back({p.positions[i], p.normals[i], color_at(p, v), uv_at(p, v), tangent_at(p, v)});
    if (s.skinning) s.smooth_skin.push_back(p.skin ? skin_vertex(*p.skin, v) : unskinned_vertex(p.positions[i]));
  }
  s.indices.insert(s.indices.end(), p.indices.begin(), p.indices.end());
}

}  // namespace

GpuScene::GpuScene(const vk::Context& ctx, const Scene& scene, std::optional<ShadingModel> override_model,
                   std::shared_ptr<const GpuTextures> textures)
    : textures_(std::move(textures)) {
  GpuSceneStreams streams;
  streams.skinning = has_skinned_primitive(scene);
  for (const Primitive& p : scene.primitives) {
    DrawItem d = draw_item_of(scene, p, override_model, streams);
    if (shading_model_info(d.model).per_triangle_inputs) append_flat_vertices(p, d, streams);
    else append_smooth_vertices(p, d, streams);
    if (d.index_count) draws_.push_back(d);
  }

  for (const Material& m : scene.materials) gpu_materials_.push_back(to_gpu(m));
  // By type, in kLightTypes' order: the specialised shaders loop over each
  // type with a constant count (shaders/lighting.glsl).
  for (const LightTypeInfo& type : kLightTypes)
    for (const Light& l : scene.lights)
      if (l.type == type.type) gpu_lights_.push_back(to_gpu(l));
  light_count_ = uint32_t(gpu_lights_.size());
  upload(ctx, scene, streams);
  if (!textures_) textures_ = std::make_shared<const GpuTextures>(ctx, scene.textures, texel_uses(scene));
}

void GpuScene::upload(const vk::Context& ctx, const Scene& scene, GpuSceneStreams& s) {
  constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (!s.smooth.empty()) smooth_vertices_ = vk::Buffer::with_data(ctx, s.smooth, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (!s.flat.empty()) flat_vertices_ = vk::Buffer::with_data(ctx, s.flat, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  if (!s.indices.empty()) indices_ = vk::Buffer::with_data(ctx, s.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  // Only hybrid's and fast-phong's shaders read the face normals (16 bytes a
  // triangle); otherwise the binding gets one unread entry.
  const bool read = std::any_of(draws_.begin(), draws_.end(),
                                [](const DrawItem& d) { return shading_model_info(d.model).reads_face_normals; });
  if (!read || s.face_normals.empty()) s.face_normals.assign(1, glm::vec4(0.0f));
  face_normals_ = vk::Buffer::with_data(ctx, s.face_normals, storage);
  instances_ = vk::Buffer::with_data(ctx, s.instances, storage);
  for (auto* skin : {&s.smooth_skin, &s.flat_skin})
    if (skin->empty()) skin->push_back(unskinned_vertex(glm::vec3(0.0f)));  // unread
  joints_ = vk::Buffer::with_data(ctx, gpu_joint_matrices(scene), storage);
  skin_vertices_ = vk::Buffer::with_data(ctx, s.smooth_skin, storage);
  flat_skin_vertices_ = vk::Buffer::with_data(ctx, s.flat_skin, storage);
  materials_ = vk::Buffer::with_data(ctx, gpu_materials_, storage);
  const VkDeviceSize align = std::max<VkDeviceSize>(ctx.properties().limits.minUniformBufferOffsetAlignment, 1);
  uniform_material_stride_ = uint32_t((sizeof(gpu::Material) + align - 1) / align * align);
  uniform_materials_ = vk::Buffer(ctx, VkDeviceSize(uniform_material_stride_) * std::max<size_t>(gpu_materials_.size(), 1),
                                  VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  for (size_t i = 0; i < gpu_materials_.size(); ++i)
    std::memcpy(static_cast<char*>(uniform_materials_.mapped()) + i * uniform_material_stride_, &gpu_materials_[i],
                sizeof(gpu::Material));
  // Also bound as the uniform array of kMaxUniformLights (bindings.glsl), so at least that long.
  std::vector<gpu::Light> lights = gpu_lights_;
  lights.resize(std::max<size_t>(lights.size(), gpu::kMaxUniformLights));
  lights_ = vk::Buffer::with_data(ctx, lights, storage | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
}

}  // namespace vkphong
