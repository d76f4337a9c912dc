#include "frame/prepared_frame.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include <Imath/half.h>

#include "frame/draw_pipelines.h"
#include "frame/environment_pass.h"
#include "frame/frame_memory.h"
#include "frame/gpu_scene.h"
#include "frame/render_area.h"
#include "frame/sampled_levels.h"
#include "frame/tiled_lighting.h"
#include "frame/reduced_normals_pass.h"
#include "requirements/requirements.h"
#include "scene/camera.h"
#include "shaders/gpu_types.h"
#include "shading/attachments.h"
#include "shading/baked_constants.h"
#include "shading/descriptor_bindings.h"
#include "shading/pipelines.h"
#include "util/error.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

// The exact counts the bench reports, in this order (VkQueryPipelineStatisticFlagBits order).
constexpr VkQueryPipelineStatisticFlags kStatistics =
    VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT | VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_GEOMETRY_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_GEOMETRY_SHADER_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT | VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
constexpr int kStatisticCount = 9;

using vk::image_barrier;

void record_copy_to_buffer(VkCommandBuffer cmd, VkImage image, VkBuffer buffer, int width, int height) {
  image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {uint32_t(width), uint32_t(height), 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                     VK_ACCESS_2_HOST_READ_BIT);
}

// One component of an attachment's row, as float (RGBA16F: a half widened exactly).
float component(const char* row, int index, ColorFormat format) {
  if (format == ColorFormat::Rgba32f) return reinterpret_cast<const float*>(row)[index];
  Imath::half h;
  h.setBits(reinterpret_cast<const uint16_t*>(row)[index]);
  return float(h);
}

// The attachments as one interleaved image: R, G, B, A, then each AOV layer's
// named channels (attachments.h). Row 0 is the top row in every source.
Image read_attachments(const std::vector<vk::Image>& colors, const std::vector<vk::Buffer>& readbacks,
                       AttachmentLayout layout, int width, int height, ColorFormat format) {
  Image image;
  image.width = width;
  image.height = height;
  // How an output channel comes from its component: as stored, or (the R plane
  // carrying coverage) its magnitude, or 1 where its sign bit is clear; the
  // planes beside it (never cleared) as stored where that bit is clear, else 0.
  enum class Read { Value, Magnitude, Coverage, Drawn };
  struct Source {
    const char* base;       // the attachment's first row
    VkDeviceSize pitch;     // bytes per row
    int components, component;
    Read read;
  };
  std::vector<Source> sources;  // per output channel
  for (size_t a = 0; a < layout.size(); ++a) {
    const VkDeviceSize row_bytes = VkDeviceSize(width) * layout[a].components * color_bytes_per_component(format);
    const char* base = static_cast<const char*>(readbacks.empty() ? colors[a].mapped() : readbacks[a].mapped());
    const VkDeviceSize pitch = readbacks.empty() ? colors[a].row_pitch() : row_bytes;
    const Read read = !layout.coverage_in_sign ? Read::Value : a == 0 ? Read::Magnitude : Read::Drawn;
    for (int c = 0; c < layout[a].components; ++c)
      if (const char* name = layout[a].channels[size_t(c)]) {
        image.channels.push_back(name);
        sources.push_back({base, pitch, layout[a].components, c, read});
      }
  }
  if (layout.coverage_in_sign) {  // A after B, from the R plane
    image.channels.push_back("A");
    sources.push_back(sources.front());
    sources.back().read = Read::Coverage;
  }
  const size_t nc = image.channels.size();
  image.pixels.resize(size_t(width) * height * nc);
  for (int y = 0; y < height; ++y) {
    float* out = image.pixels.data() + size_t(y) * width * nc;
    const char* coverage_row = sources.front().base + y * sources.front().pitch;  // the R plane's, with Read::Drawn
    for (size_t k = 0; k < nc; ++k) {
      const Source& s = sources[k];
      const char* row = s.base + y * s.pitch;
      if (s.read == Read::Drawn) {
        for (int x = 0; x < width; ++x)
          out[size_t(x) * nc + k] =
              std::signbit(component(coverage_row, x, format)) ? 0.0f : component(row, x, format);
        continue;
      }
      if (format == ColorFormat::Rgba32f && s.components == 1 && s.read == Read::Value) {  // a plane of floats
        const float* in = reinterpret_cast<const float*>(row);
        for (int x = 0; x < width; ++x) out[size_t(x) * nc + k] = in[x];
        continue;
      }
      for (int x = 0; x < width; ++x) {
        const float v = component(row, x * s.components + s.component, format);
        out[size_t(x) * nc + k] = s.read == Read::Value       ? v
                                  : s.read == Read::Magnitude ? std::fabs(v)
                                                              : (std::signbit(v) ? 0.0f : 1.0f);
      }
    }
  }
  return image;
}

// RGBA16F holds at most 65504. Brighter radiance comes back as 65504 (lavapipe
// saturates the conversion; measured) or as Inf/NaN elsewhere: either way the
// value is lost, so such an image is refused, never returned as a result.
void check_half_range(const Image& image) {
  size_t bad = 0;
  for (float v : image.pixels) bad += !(std::abs(v) < kHalfFloatMax);  // also counts NaN
  if (bad)
    fail(ErrorKind::Input, "--color-format rgba16f: " + std::to_string(bad) +
                               " value(s) reached the half-float limit 65504 (or were not finite); "
                               "render with --color-format rgba32f");
}

}  // namespace

PreparedFrame::PreparedFrame(const vk::Context& ctx, PipelineSet& pipelines, const Scene& scene,
                             const RenderSettings& settings, const Camera& camera, int width, int height,
                             bool in_place_readback, std::shared_ptr<const GpuTextures> textures)
    : ctx_(ctx), width_(width), height_(height), in_place_readback_(in_place_readback),
      color_format_(settings.color_format),
      attachments_(frame_attachments(settings.aov, BeautyLayout::Planes)),  // final once the requirements are known
      samples_(pipelines.samples()) {  // the set FrameRenderer chose (and checked) for these settings
  if (settings.precision == Precision::Fp16 && !ctx.has_float16())
    fail(ErrorKind::Device, "--precision fp16 needs shaderFloat16, which " + ctx.device_name() + " lacks");
  if (settings.precision == Precision::Fp64 && !ctx.has_float64())
    fail(ErrorKind::Device, "--precision fp64 needs shaderFloat64, which " + ctx.device_name() + " lacks");
  // refused before anything is allocated when the attachments cannot fit the device
  check_frame_memory(ctx, width, height, color_format_, int(samples_), settings.aov, !in_place_readback);
  // Levels are dropped only for textures uploaded for this frame alone (a
  // sequence's later frames reuse them, seen from elsewhere: RenderSettings).
  const glm::dmat4 view_proj = projection_matrix(camera, double(width) / height) * view_matrix(camera);
  const std::vector<uint32_t> finest_levels =
      settings.drop_unsampled_mip_levels && !textures
          ? finest_sampled_levels(scene, settings.shading, view_proj, width, height)
          : std::vector<uint32_t>{};
  gpu_scene_ = std::make_unique<GpuScene>(ctx, scene, settings.shading, std::move(textures), finest_levels);
  for (const Material& m : scene.materials) {
    std::array<int, gpu::kMapCount> maps;
    for (int s = 0; s < kMapSlotCount; ++s) maps[size_t(s)] = m.maps[s].texture;
    materials_maps_.push_back(maps);
  }
  // The pipelines are the requirements' list, the one `vkphong info` prints:
  // one per (model, BLEND) in use, or per material where its values are baked
  // in, specialised to what the scene uses (or every term with runtime
  // switches, --uber).
  const SceneRequirements requirements = analyse(scene, settings);
  for (ShadingModel m : kAllShadingModels) per_draw_values_[int(m)] = requirements.per_draw_values(m);
  attachments_ = frame_attachments(settings.aov, requirements.beauty);
  gpu::FrameConstants constants{};
  constants.view_proj = glm::mat4(view_proj);
  constants.eye = glm::vec4(homogeneous_eye(camera));
  const glm::dvec3 axis = glm::normalize(glm::dvec3(camera.camera_to_world * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
  constants.view_axis = glm::vec4(glm::vec3(axis), float(-glm::dot(axis, camera.eye())));
  constants.ambient = glm::vec4(glm::vec3(scene.ambient), 0.0f);
  constants.options = glm::uvec4(settings.specular ? uint32_t(*settings.specular) : gpu::kSpecularNone,
                                 gpu_scene_->light_count(), 0u, 0u);
  // Phong's per-tile light lists, where they apply (options.zw name them).
  tiled_ = std::make_unique<TiledLighting>(ctx, scene, *gpu_scene_, requirements, settings, constants,
                                           camera.projection == Camera::Projection::Perspective ? camera.znear : -INFINITY,
                                           width, height);
  tiled_->set_options(constants);
  frame_constants_ = vk::Buffer(ctx, sizeof(constants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  // The environment's prefiltered buffer, computed once here (a zero header without one).
  environment_ = std::make_unique<EnvironmentPass>(ctx, settings.environment.get());
  std::memcpy(frame_constants_.mapped(), &constants, sizeof(constants));

  DrawPipelines draw_pipelines;
  for (PipelineVariant v : requirements.pipeline_variants()) {
    tiled_->specialise(v);
    if (v.baked_material)  // the uniform buffers' values, compiled in
      v.specialization.baked_values =
          baked_values(constants, gpu_scene_->gpu_materials().at(*v.baked_material), gpu_scene_->gpu_lights());
    draw_pipelines.add(v, pipelines.get(v));
  }
  for (const DrawItem& d : gpu_scene_->draws())
    if (!draw_pipelines.of(d))
      throw std::logic_error(std::string("a ") + to_string(d.model) + (d.blend ? " BLEND" : "") +
                             " draw has no pipeline in the scene's requirements");  // a bug, not the user's

  // Reading the attachment in place saves a 16-byte-per-pixel copy and a second
  // allocation whose first touch costs page faults (measured in docs/performance.md).
  // reduced-normals' compute passes write the single-sample attachments as
  // rgba32f storage images (shaders/reduced_normals.glsl's format qualifiers):
  // neither MSAA nor rgba16f can be combined with it.
  for (ShadingModel m : kAllShadingModels)
    if (draw_pipelines.uses(m) && shading_model_info(m).stage == LightingStage::Deferred) deferred_model_ = m;
  const bool reduced = deferred_model_.has_value();
  if (reduced && (samples_ != VK_SAMPLE_COUNT_1_BIT || color_format_ != ColorFormat::Rgba32f))
    fail(ErrorKind::Usage, "reduced-normals lights pixels in a compute pass that writes rgba32f, one sample per "
                           "pixel: it cannot be combined with --samples > 1 or --color-format rgba16f");
  for (const AttachmentChannels& a : attachments_)
    if (reduced && !ReducedNormalsPass::storage_supported(ctx, vk_color_format(color_format_, a.components),
                                                          in_place_readback_))
      in_place_readback = in_place_readback_ = false;
  for (const AttachmentChannels& a : attachments_)
    colors_.emplace_back(ctx, width, height, vk_color_format(color_format_, a.components),
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                             VK_IMAGE_USAGE_TRANSFER_DST_BIT | (reduced ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u),
                         VK_IMAGE_ASPECT_COLOR_BIT, in_place_readback);
  // MSAA: draw into multisampled images, resolved at the end of rendering into
  // colors_ (the same readback as without MSAA). Depth is per sample and never read.
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    for (const AttachmentChannels& a : attachments_)
      msaa_colors_.emplace_back(ctx, width, height, vk_color_format(color_format_, a.components),
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, false, samples_);
  depth_ = vk::Image(ctx, width, height, kDepthFormat,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                     VK_IMAGE_ASPECT_DEPTH_BIT, false, samples_);
  for (const vk::Image& image : msaa_colors_.empty() ? colors_ : msaa_colors_) fill_aliases_.emplace_back(ctx, image);
  // reduced-normals' compute passes write every pixel: its frames keep the whole image.
  render_area_ = settings.bounded_render_area && !reduced ? drawn_bounds(scene, constants.view_proj, width, height)
                                                          : VkRect2D{{0, 0}, {uint32_t(width), uint32_t(height)}};
  if (!in_place_readback)
    for (const AttachmentChannels& a : attachments_)
      readbacks_.emplace_back(ctx, VkDeviceSize(width) * height * a.components * color_bytes_per_component(color_format_),
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  create_descriptors(pipelines.set_layout(), pipelines.texture_set_layout());
  if (reduced)
    reduced_ = std::make_unique<ReducedNormalsPass>(
        ctx, requirements.specialization(), settings.precision, settings.aov, width, height, settings.reduced_step,
        ReducedNormalsPass::Buffers{frame_constants_.handle(), gpu_scene_->lights().handle(),
                                    gpu_scene_->materials().handle(), environment_->buffer()},
        colors_);
  create_queries();
  if (!reduced) prepare_attachments();
  record(pipelines.layout(), draw_pipelines, camera.eye());
}

PreparedFrame::~PreparedFrame() = default;

double PreparedFrame::environment_prefilter_ms() const { return environment_->prefilter_ms(); }

std::shared_ptr<const GpuTextures> PreparedFrame::textures() const { return gpu_scene_->shared_textures(); }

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

namespace {

// Where a colour image rests between frames: what record() leaves it in.
VkImageLayout resting_layout(bool msaa_image, bool in_place_readback) {
  if (msaa_image) return VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  return in_place_readback ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
}

constexpr VkImageSubresourceRange kColorRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
constexpr VkClearColorValue kClearColor{{0.0f, 0.0f, 0.0f, 0.0f}};  // alpha 0: not covered; AOVs 0 where nothing is drawn
constexpr VkClearColorValue kUncoveredRed{{-0.0f, 0.0f, 0.0f, 0.0f}};  // the R plane carrying coverage in its sign

// What attachment `a` of `layout` is cleared to; as the 32-bit pattern of a
// fill too (two half-float pixels per dword in RGBA16F's planes).
const VkClearColorValue& clear_value(AttachmentLayout layout, size_t a) {
  return layout.coverage_in_sign && a == 0 ? kUncoveredRed : kClearColor;
}
uint32_t clear_bits(AttachmentLayout layout, size_t a, ColorFormat format) {
  if (!(layout.coverage_in_sign && a == 0)) return 0u;
  return format == ColorFormat::Rgba16f ? 0x80008000u : kUncoveredRedBits;
}
// Whether a frame clears attachment `a` of `layout`: all but the planes beside
// an R plane that carries coverage, which the readback takes only where a
// fragment was drawn (every fragment writes all three), 0 elsewhere.
bool cleared_per_frame(AttachmentLayout layout, size_t a) { return !layout.coverage_in_sign || a == 0; }
constexpr VkPipelineStageFlags2 kAttachmentStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkAccessFlags2 kAttachmentAccess = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;

// vkCmdClearColorImage of all of `image` to `value` (its contents discarded first), left in `to`.
void clear_color_image(VkCommandBuffer cmd, VkImage image, const VkClearColorValue& value, VkImageLayout to,
                       VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &kColorRange);
  image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, to,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, dst_stage, dst_access);
}

}  // namespace

void PreparedFrame::prepare_attachments() {
  const bool whole = covers(render_area_, width_, height_);
  ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
    for (const auto* images : {&colors_, &msaa_colors_})
      for (size_t a = 0; a < images->size(); ++a) {
        const vk::Image& color = (*images)[a];
        const VkImageLayout rest = resting_layout(images == &msaa_colors_, in_place_readback_);
        if (whole || !cleared_per_frame(attachments_, a))  // every frame clears all of it, or it is masked
          image_barrier(cmd, color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, rest,
                        VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
        else
          clear_color_image(cmd, color.handle(), clear_value(attachments_, a), rest,
                            VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
      }
  });
}

PreparedFrame::ForwardLoads PreparedFrame::record_clears(VkCommandBuffer cmd) const {
  const bool whole = covers(render_area_, width_, height_);
  const bool msaa = !msaa_colors_.empty();
  const std::vector<vk::Image>& drawn = msaa ? msaa_colors_ : colors_;
  const VkImageLayout rest = resting_layout(msaa, in_place_readback_);
  ForwardLoads loads{std::vector<VkAttachmentLoadOp>(drawn.size(), VK_ATTACHMENT_LOAD_OP_LOAD)};
  // The fill clears the render area's rows whole, the render pass the area
  // alone; both run on lavapipe's one queue thread. Per byte the render pass's
  // clear of a plane costs ~1.4 times the fill (whole 1920x1080 frames, 4
  // planes: 1.2-1.5 against 1.6-2.6 ms) and of an RGBA32F pixel far more (a
  // 16-byte copy per pixel), so a plane is cleared by the render pass where
  // the area spans less than 70 % of the rows (the cat: 860 of 1920 pixels;
  // its Gouraud frame 5.97 -> 5.57 ms, medians of 8 interleaved rounds).
  const bool narrow = uint64_t(render_area_.extent.width) * 10 < uint64_t(width_) * 7;
  for (size_t a = 0; a < drawn.size(); ++a) {
    const vk::Image& image = drawn[a];
    const vk::ImageMemoryAlias& alias = fill_aliases_[a];
    if (!cleared_per_frame(attachments_, a)) {  // masked at readback by the R plane
      image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                    kAttachmentStage, kAttachmentAccess);
      loads.colors[a] = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
      continue;
    }
    // The render area's rows, whole (one contiguous range; what lies beside
    // the area is cleared already): zero bits are (0, 0, 0, 0), kUncoveredRedBits
    // -0.0. A fill writes whole dwords: a range that is not (an odd-width RGBA16F
    // plane without row padding) is the render pass's to clear.
    const VkDeviceSize pitch = image.row_pitch();
    const VkDeviceSize first = image.subresource_offset() + VkDeviceSize(render_area_.offset.y) * pitch;
    const VkDeviceSize bytes =
        alias ? std::min(VkDeviceSize(render_area_.extent.height) * pitch, alias.size() - first) : 0;
    if (alias && first % 4 == 0 && bytes % 4 == 0 && !(narrow && attachments_[a].components == 1)) {
      image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, whole ? VK_IMAGE_LAYOUT_UNDEFINED : rest,
                    VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
      vkCmdFillBuffer(cmd, alias.handle(), first, bytes, clear_bits(attachments_, a, color_format_));
      image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, kAttachmentStage, kAttachmentAccess);
    } else if (whole) {
      clear_color_image(cmd, image.handle(), clear_value(attachments_, a), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        kAttachmentStage, kAttachmentAccess);
    } else {
      // A part of the image: the render pass clears its render area (it draws
      // something there, so the clear runs inside the timestamps).
      image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, rest, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, kAttachmentStage, kAttachmentAccess);
      loads.colors[a] = VK_ATTACHMENT_LOAD_OP_CLEAR;
    }
  }
  if (msaa)  // the resolve targets: written inside the render area, kept outside it
    for (const vk::Image& image : colors_)
      image_barrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                    whole ? VK_IMAGE_LAYOUT_UNDEFINED : resting_layout(false, in_place_readback_),
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                    kAttachmentStage, kAttachmentAccess);
  constexpr VkPipelineStageFlags2 kDepthStages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  constexpr VkAccessFlags2 kDepthAccess =
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  if (!whole) {  // the render pass clears the render area; nothing reads depth outside it
    image_barrier(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, kDepthStages,
                  kDepthAccess);
    loads.depth = VK_ATTACHMENT_LOAD_OP_CLEAR;
    return loads;
  }
  // The whole image, before the render pass: with nothing drawn, lavapipe runs
  // a render pass's clears after the last timestamp.
  image_barrier(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const VkClearDepthStencilValue far{0.0f, 0};  // reversed depth: 0 is infinitely far
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
  vkCmdClearDepthStencilImage(cmd, depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
  image_barrier(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                kDepthStages, kDepthAccess);
  return loads;
}

void PreparedFrame::create_queries() {
  VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qpi.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(ctx_.device(), &qpi, nullptr, timestamps_.put({ctx_.device()})));
  if (ctx_.has_pipeline_statistics()) {
    VkQueryPoolCreateInfo spi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    spi.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    spi.queryCount = 1;
    spi.pipelineStatistics = kStatistics;
    VK_CHECK(vkCreateQueryPool(ctx_.device(), &spi, nullptr, statistics_.put({ctx_.device()})));
  }
}

namespace {

// Binds pipelines and records draws, rebinding set 0 (at the material's
// dynamic offset) and set 1 (the material's maps) only when they change.
class DrawRecorder {
 public:
  DrawRecorder(VkCommandBuffer cmd, VkPipelineLayout layout, const GpuScene& scene, VkDescriptorSet set,
               const std::vector<VkDescriptorSet>& texture_sets, const std::vector<uint32_t>& material_set)
      : cmd_(cmd), layout_(layout), scene_(scene), set_(set), texture_sets_(texture_sets), material_set_(material_set) {}

  // Draws d with its pipeline, bound (with the vertex and index buffers) when it changes.
  void draw(const DrawPipelines& pipelines, const DrawItem& d) {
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

  // Opaque and MASK draws first, grouped by shading model (`skip`: drawn
  // already, into the deferred G-buffer); then BLEND draws, back to front by the
  // distance of their bounding-box centre from the eye (ties keep file order).
  void forward_draws(const DrawPipelines& pipelines, std::optional<ShadingModel> skip, const glm::dvec3& eye) {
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

}  // namespace

// reduced-normals' passes clear depth and write every pixel of the colour
// images: the frame starts by discarding their contents.
void PreparedFrame::record_deferred_start(VkCommandBuffer cmd) const {
  for (const vk::Image& color : colors_)
    image_barrier(cmd, color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  image_barrier(cmd, depth_.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
}

// The forward pass over the frame's attachments (MSAA: drawn multisampled,
// resolved into colors_), loading or clearing them as `loads` says.
void PreparedFrame::begin_forward_rendering(VkCommandBuffer cmd, const ForwardLoads& loads) const {
  std::vector<VkRenderingAttachmentInfo> color_atts;
  for (size_t a = 0; a < colors_.size(); ++a) {
    VkRenderingAttachmentInfo att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    att.imageView = colors_[a].view();
    att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    att.loadOp = loads.colors[a];
    att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att.clearValue.color = clear_value(attachments_, a);
    if (!msaa_colors_.empty()) {
      // Float formats resolve only by AVERAGE: every layer, the normal/depth one
      // too, is the mean of its samples (at a silhouette, mixed with the cleared 0).
      att.imageView = msaa_colors_[a].view();
      att.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;  // only the resolved image is read
      att.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
      att.resolveImageView = colors_[a].view();
      att.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    color_atts.push_back(att);
  }
  VkRenderingAttachmentInfo depth_att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_att.imageView = depth_.view();
  depth_att.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_att.loadOp = loads.depth;
  depth_att.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_att.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is infinitely far
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = render_area_;
  ri.layerCount = 1;
  ri.colorAttachmentCount = uint32_t(color_atts.size());
  ri.pColorAttachments = color_atts.data();
  ri.pDepthAttachment = &depth_att;
  vkCmdBeginRendering(cmd, &ri);
}

// The colour images to the host: in place (to GENERAL, host-visible) or copied
// into the readback buffers.
void PreparedFrame::record_readback(VkCommandBuffer cmd) const {
  for (size_t a = 0; a < colors_.size(); ++a) {
    if (in_place_readback_)
      image_barrier(cmd, colors_[a].handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    else
      record_copy_to_buffer(cmd, colors_[a].handle(), readbacks_[a].handle(), width_, height_);
  }
}

// Recorded once; draw() submits it again for every frame.
void PreparedFrame::record(VkPipelineLayout layout, const DrawPipelines& pipelines, const glm::dvec3& eye) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx_.command_pool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(ctx_.device(), &ai, cmd_.put({ctx_.device(), ctx_.command_pool()})));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(ctx_.device(), &fci, nullptr, fence_.put({ctx_.device()})));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));
  VkCommandBuffer cmd = cmd_;

  vkCmdResetQueryPool(cmd, timestamps_, 0, 2);
  if (statistics_) vkCmdResetQueryPool(cmd, statistics_, 0, 1);
  // The span begins before the clears: they are part of what the frame costs.
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
  if (statistics_) vkCmdBeginQuery(cmd, statistics_, 0, 0);
  ForwardLoads loads{std::vector<VkAttachmentLoadOp>(colors_.size(), VK_ATTACHMENT_LOAD_OP_LOAD)};
  if (reduced_) record_deferred_start(cmd);
  else loads = record_clears(cmd);

  VkViewport viewport{0.0f, 0.0f, float(width_), float(height_), 0.0f, 1.0f};
  const VkRect2D scissor = render_area_;
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  DrawRecorder recorder(cmd, layout, *gpu_scene_, set_, texture_sets_, material_set_);
  // The deferred model first: its G-buffer pass clears the shared depth buffer
  // and its compute passes write every pixel of the attachments, which the
  // forward draws below then load (frame/reduced_normals_pass.h).
  if (reduced_) {
    reduced_->begin_gbuffer(cmd, depth_);
    for (const DrawItem& d : gpu_scene_->draws())
      if (d.model == *deferred_model_ && !d.blend) recorder.draw(pipelines, d);
    reduced_->light(cmd, colors_, depth_);
  }
  begin_forward_rendering(cmd, loads);
  recorder.forward_draws(pipelines, deferred_model_, eye);
  vkCmdEndRendering(cmd);
  if (statistics_) vkCmdEndQuery(cmd, statistics_, 0);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps_, 1);
  record_readback(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
}

FrameStats PreparedFrame::draw() {
  VK_CHECK(vkResetFences(ctx_.device(), 1, fence_.address()));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = cmd_.address();
  const auto start = std::chrono::steady_clock::now();
  VK_CHECK(vkQueueSubmit(ctx_.queue(), 1, &si, fence_));
  VK_CHECK(vkWaitForFences(ctx_.device(), 1, fence_.address(), VK_TRUE, UINT64_MAX));
  FrameStats stats;
  stats.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  uint64_t ticks[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(ctx_.device(), timestamps_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  stats.gpu_ms = double(ticks[1] - ticks[0]) * ctx_.properties().limits.timestampPeriod * 1e-6;
  if (statistics_) {
    uint64_t counts[kStatisticCount] = {};
    VK_CHECK(vkGetQueryPoolResults(ctx_.device(), statistics_, 0, 1, sizeof(counts), counts, sizeof(counts),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    stats.has_statistics = true;
    stats.input_vertices = counts[0];
    stats.input_primitives = counts[1];
    stats.vs_invocations = counts[2];
    stats.gs_invocations = counts[3];  // 0 unless a geometry stage runs (hybrid, fast-phong)
    stats.gs_primitives = counts[4];
    stats.clipping_invocations = counts[5];
    stats.clipping_primitives = counts[6];
    stats.fs_invocations = counts[7];
    stats.cs_invocations = counts[8];
  }
  if (reduced_) {
    const ReducedNormalsCounts c = reduced_->counts();
    stats.reduced_interpolated = c.interpolated;
    stats.reduced_fallback = c.fallback;
  }
  return stats;
}

Image PreparedFrame::read_image() const {
  Image image = read_attachments(colors_, readbacks_, attachments_, width_, height_, color_format_);
  if (color_format_ == ColorFormat::Rgba16f) check_half_range(image);
  return image;
}

double PreparedFrame::attachment_bytes() const {
  const double pixels = double(width_) * height_;
  const double color = pixels * double(color_bytes_per_component(color_format_)) * double(attachments_.components());
  return color * (1.0 + (msaa_colors_.empty() ? 0.0 : double(samples_))) + pixels * 4.0 * double(samples_);
}

}  // namespace vkphong
