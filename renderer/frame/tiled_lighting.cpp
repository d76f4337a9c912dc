#include "frame/tiled_lighting.h"

#include <string>

#include "frame/gpu_scene.h"
#include "vk/context.h"

namespace vkphong {
namespace {

// Lane loads need every lane of an 8-wide subgroup to run, covered or not, as
// llvmpipe's do (its fragment shader is one 4x4 block in two 4x2 halves).
bool runs_every_lane(const vk::Context& ctx) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &properties);
  return subgroup.subgroupSize == 8 && ctx.device_name().find("llvmpipe") != std::string::npos;
}

bool fragment_subgroups(const vk::Context& ctx) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &properties);
  const VkSubgroupFeatureFlags needed = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_VOTE_BIT |
                                        VK_SUBGROUP_FEATURE_BALLOT_BIT | VK_SUBGROUP_FEATURE_SHUFFLE_BIT;
  return (subgroup.supportedStages & VK_SHADER_STAGE_FRAGMENT_BIT) && (subgroup.supportedOperations & needed) == needed;
}

}  // namespace

TiledLighting::TiledLighting(const vk::Context& ctx, const Scene& scene, const GpuScene& gpu_scene,
                             const ShaderFeatures& features, const RenderSettings& settings,
                             const gpu::FrameConstants& constants, double znear, int width, int height) {
  const std::vector<gpu::Light>& lights = gpu_scene.gpu_lights();
  LightTileInputs in;
  in.lights = &lights;
  in.directional = features.lights[size_t(LightType::Directional)];
  in.point = features.lights[size_t(LightType::Point)];
  in.spot = features.lights[size_t(LightType::Spot)];
  const uint32_t count = in.directional + in.point + in.spot;
  const std::optional<glm::dvec3> material = material_bound(gpu_scene.gpu_materials(), features);
  applies_ = count > gpu::kBakedLights && count <= gpu::kMaxTiledLights && count == lights.size() &&
             in.point + in.spot > 0 && material &&
             ctx.properties().limits.maxUniformBufferRange >= gpu::kMaxTiledLights * sizeof(gpu::Light) &&
             fragment_subgroups(ctx);
  std::vector<gpu::Light> padded(gpu::kMaxTiledLights);
  std::vector<uint32_t> bits(16, 0u);
  if (applies_) {
    std::copy(lights.begin(), lights.end(), padded.begin());
    in.view_proj = glm::dmat4(constants.view_proj);
    in.view_axis = glm::dvec4(constants.view_axis);
    in.znear = znear;
    in.geometry = geometry_box(scene);
    in.width = width;
    in.height = height;
    in.material = *material;
    in.error = settings.light_cull_error;
    grid_ = cull_light_tiles(in);
    // Light.position.w of this copy (unused by the shaders otherwise): the
    // cosine below which tiled_lights.glsl skips the light's highlight, from
    // the same per-light share of the error as the lists.
    const HighlightBound highlight = highlight_bound(gpu_scene.gpu_materials());
    const uint32_t positional = in.point + in.spot;
    for (uint32_t i = in.directional; i < count; ++i)
      padded[i].position.w = highlight_skip_cosine(lights[i], in.geometry, highlight, in.error / positional);
    // A point light's intensity in its direction's xyz (a point light has
    // none): its terms then read dwords 0-7 alone (tiled_light()).
    for (uint32_t i = in.directional; i < in.directional + in.point; ++i)
      padded[i].direction = glm::vec4(glm::vec3(lights[i].intensity), lights[i].direction.w);
    bits = grid_.bits;
    lane_loads_ = runs_every_lane(ctx);
  }
  lights_ = vk::Buffer::with_data(ctx, padded, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  bits_ = vk::Buffer::with_data(ctx, bits, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

void TiledLighting::set_options(gpu::FrameConstants& constants) const {
  constants.options.z = applies_ ? grid_.columns : 0u;
  constants.options.w = applies_ ? grid_.all_lights_list() : 0u;
}

void TiledLighting::specialise(PipelineVariant& v) const {
  // Flat varyings carry the options only with a highlight (flat_constants.glsl): not there.
  if (!applies_ || v.model != ShadingModel::Phong || v.specialization.uber || v.specialization.flat_constants) return;
  v.specialization.tiled_lights = true;
  v.specialization.lane_loads = lane_loads_;
}

}  // namespace vkphong
