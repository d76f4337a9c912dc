// PreparedFrame: its resources made in the constructor, its submission, and
// its image read back. The rest of the class, one concern a file:
// frame_descriptors.cpp (sets 0 and 1), frame_clears.cpp (the clear strategy),
// frame_recording.cpp (the command buffer), frame_queries.cpp (timestamps and
// statistics), with draw_recorder.h and attachment_readback.h.
#include "frame/prepared_frame.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "frame/attachment_readback.h"
#include "frame/draw_pipelines.h"
#include "frame/environment_pass.h"
#include "frame/frame_memory.h"
#include "frame/gpu_scene.h"
#include "frame/reduced_normals_pass.h"
#include "frame/render_area.h"
#include "frame/tiled_lighting.h"
#include "requirements/requirements.h"
#include "scene/camera.h"
#include "shaders/gpu_types.h"
#include "shading/attachments.h"
#include "shading/baked_constants.h"
#include "shading/pipelines.h"
#include "util/error.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {

namespace {

void require_precision_support(const vk::Context& ctx, Precision precision) {
  if (precision == Precision::Fp16 && !ctx.has_float16())
    fail(ErrorKind::Device, "--precision fp16 needs shaderFloat16, which " + ctx.device_name() + " lacks");
  if (precision == Precision::Fp64 && !ctx.has_float64())
    fail(ErrorKind::Device, "--precision fp64 needs shaderFloat64, which " + ctx.device_name() + " lacks");
}

// The frame's set-0 uniform block but for the tiled lights' fields (TiledLighting::set_options).
gpu::FrameConstants frame_constants_of(const Scene& scene, const RenderSettings& settings, const Camera& camera,
                                       const glm::dmat4& view_proj, uint32_t light_count) {
  gpu::FrameConstants constants{};
  constants.view_proj = glm::mat4(view_proj);
  constants.eye = glm::vec4(homogeneous_eye(camera));
  const glm::dvec3 axis = glm::normalize(glm::dvec3(camera.camera_to_world * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
  constants.view_axis = glm::vec4(glm::vec3(axis), float(-glm::dot(axis, camera.eye())));
  constants.ambient = glm::vec4(glm::vec3(scene.ambient), 0.0f);
  constants.options = glm::uvec4(settings.specular ? uint32_t(*settings.specular) : gpu::kSpecularNone,
                                 light_count, 0u, 0u);
  return constants;
}

}  // namespace

PreparedFrame::PreparedFrame(const vk::Context& ctx, PipelineSet& pipelines, const Scene& scene,
                             const RenderSettings& settings, const Camera& camera, int width, int height,
                             bool in_place_readback, std::shared_ptr<const GpuTextures> textures)
    : ctx_(ctx), width_(width), height_(height), in_place_readback_(in_place_readback),
      color_format_(settings.color_format),
      attachments_(frame_attachments(settings.aov, BeautyLayout::Planes)),  // final once the requirements are known
      samples_(pipelines.samples()) {  // the set FrameRenderer chose (and checked) for these settings
  require_precision_support(ctx, settings.precision);
  // refused before anything is allocated when the attachments cannot fit the device
  check_frame_memory(ctx, width, height, color_format_, int(samples_), settings.aov, !in_place_readback);
  gpu_scene_ = std::make_unique<GpuScene>(ctx, scene, settings.shading, std::move(textures));
  const glm::dmat4 view_proj = projection_matrix(camera, double(width) / height) * view_matrix(camera);
  for (const Material& m : scene.materials) {
    std::array<int, gpu::kMapCount> maps;
    for (int s = 0; s < kMapSlotCount; ++s) maps[size_t(s)] = m.maps[s].texture;
    materials_maps_.push_back(maps);
  }
  // The pipelines are the requirements' list, the one `vkphong info` prints:
  // one per (model, BLEND) in use, or per material where its values are baked
  // in, specialised to what the scene uses (or every term with runtime
  // switches, --uber).
  SceneRequirements requirements = analyse(scene, settings);
  if (requirements.beauty == BeautyLayout::CoveragePlanes &&
      !coverage_pair_fits(uint64_t(width) * uint64_t(height), color_bytes_per_component(settings.color_format)))
    requirements.beauty = BeautyLayout::Planes;
  for (ShadingModel m : kAllShadingModels) per_draw_values_[int(m)] = requirements.per_draw_values(m);
  attachments_ = frame_attachments(settings.aov, requirements.beauty);
  gpu::FrameConstants constants = frame_constants_of(scene, settings, camera, view_proj, gpu_scene_->light_count());
  // Phong's per-tile light lists, where they apply (options.zw name them).
  tiled_ = std::make_unique<TiledLighting>(ctx, scene, *gpu_scene_, requirements, settings, constants,
                                           camera.projection == Camera::Projection::Perspective ? camera.znear : -INFINITY,
                                           width, height);
  tiled_->set_options(constants);
  frame_constants_ = vk::Buffer(ctx, sizeof(constants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  // The environment's prefiltered buffer, computed once here (a zero header without one).
  environment_ = std::make_unique<EnvironmentPass>(ctx, settings.environment.get());
  std::memcpy(frame_constants_.mapped(), &constants, sizeof(constants));

  const DrawPipelines draw_pipelines = create_draw_pipelines(pipelines, requirements, constants);
  for (ShadingModel m : kAllShadingModels)
    if (draw_pipelines.uses(m) && shading_model_info(m).stage == LightingStage::Deferred) deferred_model_ = m;
  const bool reduced = deferred_model_.has_value();
  create_attachments(reduced);
  // reduced-normals' compute passes write every pixel: its frames keep the whole image.
  render_area_ = settings.bounded_render_area && !reduced ? drawn_bounds(scene, constants.view_proj, width, height)
                                                          : VkRect2D{{0, 0}, {uint32_t(width), uint32_t(height)}};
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

DrawPipelines PreparedFrame::create_draw_pipelines(PipelineSet& pipelines, const SceneRequirements& requirements,
                                                   const gpu::FrameConstants& constants) const {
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
  return draw_pipelines;
}

void PreparedFrame::create_attachments(bool reduced) {
  // Reading the attachment in place saves a 16-byte-per-pixel copy and a second
  // allocation whose first touch costs page faults (measured in docs/performance.md).
  // reduced-normals' compute passes write the single-sample attachments as
  // rgba32f storage images (shaders/reduced_normals.glsl's format qualifiers):
  // neither MSAA nor rgba16f can be combined with it.
  if (reduced && (samples_ != VK_SAMPLE_COUNT_1_BIT || color_format_ != ColorFormat::Rgba32f))
    fail(ErrorKind::Usage, "reduced-normals lights pixels in a compute pass that writes rgba32f, one sample per "
                           "pixel: it cannot be combined with --samples > 1 or --color-format rgba16f");
  for (const AttachmentChannels& a : attachments_)
    if (reduced && !ReducedNormalsPass::storage_supported(ctx_, vk_color_format(color_format_, a.components),
                                                          in_place_readback_))
      in_place_readback_ = false;
  for (const AttachmentChannels& a : attachments_)
    colors_.emplace_back(ctx_, width_, height_, vk_color_format(color_format_, a.components),
                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                             VK_IMAGE_USAGE_TRANSFER_DST_BIT | (reduced ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u),
                         VK_IMAGE_ASPECT_COLOR_BIT, in_place_readback_);
  // MSAA: draw into multisampled images, resolved at the end of rendering into
  // colors_ (the same readback as without MSAA). Depth is per sample and never read.
  if (samples_ != VK_SAMPLE_COUNT_1_BIT)
    for (const AttachmentChannels& a : attachments_)
      msaa_colors_.emplace_back(ctx_, width_, height_, vk_color_format(color_format_, a.components),
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, false, samples_);
  depth_ = vk::Image(ctx_, width_, height_, kDepthFormat,
                     VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                     VK_IMAGE_ASPECT_DEPTH_BIT, false, samples_);
  for (const vk::Image& image : msaa_colors_.empty() ? colors_ : msaa_colors_) fill_aliases_.emplace_back(ctx_, image);
  if (!in_place_readback_)
    for (const AttachmentChannels& a : attachments_)
      readbacks_.emplace_back(ctx_, VkDeviceSize(width_) * height_ * a.components * color_bytes_per_component(color_format_),
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

PreparedFrame::~PreparedFrame() = default;

double PreparedFrame::environment_prefilter_ms() const { return environment_->prefilter_ms(); }

std::shared_ptr<const GpuTextures> PreparedFrame::textures() const { return gpu_scene_->shared_textures(); }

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
  read_queries(stats);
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
