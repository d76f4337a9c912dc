#include "frame/frame_renderer.h"

#include <cstring>

#include "frame/gpu_scene.h"
#include "scene/camera.h"
#include "shaders/gpu_types.h"
#include "shading/attachments.h"
#include "shading/pipelines.h"
#include "util/error.h"
#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/image.h"

namespace vkphong {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr int kChannels = 4;  // per attachment

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                   VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = src_stage;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stage;
  b.dstAccessMask = dst_access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void record_copy_to_buffer(VkCommandBuffer cmd, VkImage image, VkBuffer buffer, int width, int height) {
  image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {uint32_t(width), uint32_t(height), 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// The attachments as one interleaved image: R, G, B, A, then each AOV layer's
// named channels (attachments.h). Row 0 is the top row in every source.
Image read_attachments(const std::vector<vk::Image>& colors, const std::vector<vk::Buffer>& readbacks, int width,
                       int height) {
  Image image;
  image.width = width;
  image.height = height;
  std::vector<std::pair<size_t, int>> sources;  // (attachment, component) per output channel
  for (size_t a = 0; a < colors.size(); ++a)
    for (int c = 0; c < kChannels; ++c)
      if (const char* name = kAttachments[a].channels[size_t(c)]) {
        image.channels.push_back(name);
        sources.emplace_back(a, c);
      }
  const size_t nc = image.channels.size();
  const VkDeviceSize row_bytes = VkDeviceSize(width) * sizeof(float) * kChannels;
  if (colors.size() == 1 && readbacks.empty() && colors[0].row_pitch() == row_bytes) {
    // The common case, the beauty image alone and tightly packed: one copy.
    const float* src = static_cast<const float*>(colors[0].mapped());
    image.pixels.assign(src, src + size_t(width) * height * kChannels);
    return image;
  }
  image.pixels.resize(size_t(width) * height * nc);
  for (size_t k = 0; k < nc; ++k) {
    const auto [a, c] = sources[k];
    const char* base = static_cast<const char*>(readbacks.empty() ? colors[a].mapped() : readbacks[a].mapped());
    const VkDeviceSize pitch = readbacks.empty() ? colors[a].row_pitch() : row_bytes;
    for (int y = 0; y < height; ++y) {
      const float* row = reinterpret_cast<const float*>(base + y * pitch);
      float* out = image.pixels.data() + size_t(y) * width * nc + k;
      for (int x = 0; x < width; ++x) out[size_t(x) * nc] = row[x * kChannels + c];
    }
  }
  return image;
}

}  // namespace

void default_image_size(const Scene& scene, int camera_index, int& width, int& height) {
  width = 1024;
  height = 768;
  size_t i = camera_index < 0 ? 0 : size_t(camera_index);
  if (i < scene.cameras.size() && scene.cameras[i].aspect_ratio > 0.0)
    height = std::max(1, int(std::lround(width / scene.cameras[i].aspect_ratio)));
}

Camera choose_camera(const Scene& scene, int index, double viewport_aspect, std::vector<std::string>* notes) {
  if (index >= 0) {
    if (size_t(index) >= scene.cameras.size())
      fail(ErrorKind::Usage, "--camera " + std::to_string(index) + ": the scene has " +
                                 std::to_string(scene.cameras.size()) + " camera(s)");
    return scene.cameras[size_t(index)];
  }
  if (!scene.cameras.empty()) return scene.cameras[0];
  if (notes) notes->push_back("the scene has no camera: placed one on +Z that frames its bounding box");
  return framing_camera(scene.bounds_min, scene.bounds_max, viewport_aspect);
}

FrameRenderer::FrameRenderer(const vk::Context& ctx, const FrameRendererOptions& options)
    : ctx_(ctx),
      in_place_readback_(options.in_place_readback && vk::Image::host_readable_attachment_supported(ctx, kColorFormat)),
      pipelines_(std::make_unique<PipelineSet>(ctx, kColorFormat, kDepthFormat)) {
  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = 1;
  dpi.poolSizeCount = 2;
  dpi.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(ctx.device(), &dpi, nullptr, &descriptor_pool_));
  VkQueryPoolCreateInfo qpi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qpi.queryType = VK_QUERY_TYPE_TIMESTAMP;
  qpi.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(ctx.device(), &qpi, nullptr, &timestamps_));
}

FrameRenderer::~FrameRenderer() {
  vkDestroyQueryPool(ctx_.device(), timestamps_, nullptr);
  vkDestroyDescriptorPool(ctx_.device(), descriptor_pool_, nullptr);
}

RenderResult FrameRenderer::render(const Scene& scene, const RenderSettings& settings) {
  RenderResult result;
  int width = settings.width, height = settings.height;
  if (width <= 0 || height <= 0) default_image_size(scene, settings.camera, width, height);
  result.camera = choose_camera(scene, settings.camera, double(width) / height, &result.notes);
  if (scene.lights.empty() && scene.ambient == glm::dvec3(0.0))
    result.notes.push_back("the scene has no lights and no extras.ambient: only emission will show");
  const Camera& camera = result.camera;
  const double aspect = effective_aspect(camera, width, height);

  if (settings.precision == Precision::Fp16 && !ctx_.has_float16())
    fail(ErrorKind::Device, "--precision fp16 needs shaderFloat16, which " + ctx_.device_name() + " lacks");
  if (settings.precision == Precision::Fp64 && !ctx_.has_float64())
    fail(ErrorKind::Device, "--precision fp64 needs shaderFloat64, which " + ctx_.device_name() + " lacks");
  GpuScene gpu_scene(ctx_, scene, settings.shading);
  VkPipeline pipelines[kShadingModelCount] = {};
  for (int m = 0; m < kShadingModelCount; ++m)
    if (gpu_scene.uses(ShadingModel(m)))
      pipelines[m] = pipelines_->get({ShadingModel(m), settings.precision, settings.aov});

  gpu::FrameConstants constants{};
  constants.view_proj = glm::mat4(projection_matrix(camera, aspect) * view_matrix(camera));
  constants.eye = glm::vec4(glm::vec3(camera.eye()), 1.0f);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(camera.camera_to_world * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
  constants.view_axis = glm::vec4(glm::vec3(axis), 0.0f);
  constants.ambient = glm::vec4(glm::vec3(scene.ambient), 0.0f);
  constants.options = glm::uvec4(settings.specular ? uint32_t(*settings.specular) : gpu::kSpecularNone,
                                 gpu_scene.light_count(), 0u, 0u);
  vk::Buffer frame_buffer(ctx_, sizeof(constants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  std::memcpy(frame_buffer.mapped(), &constants, sizeof(constants));

  // Reading the attachment in place saves a 16-byte-per-pixel copy and a second
  // allocation whose first touch costs page faults (measured in docs/performance.md).
  const int attachment_count = settings.aov ? kAovAttachmentCount : kBeautyAttachmentCount;
  std::vector<vk::Image> colors;
  for (int a = 0; a < attachment_count; ++a)
    colors.emplace_back(ctx_, width, height, kColorFormat,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                        VK_IMAGE_ASPECT_COLOR_BIT, in_place_readback_);
  vk::Image depth(ctx_, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                  VK_IMAGE_ASPECT_DEPTH_BIT);
  const VkDeviceSize row_bytes = VkDeviceSize(width) * sizeof(float) * kChannels;
  std::vector<vk::Buffer> readbacks;
  if (!in_place_readback_)
    for (int a = 0; a < attachment_count; ++a)
      readbacks.emplace_back(ctx_, row_bytes * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  VK_CHECK(vkResetDescriptorPool(ctx_.device(), descriptor_pool_, 0));
  VkDescriptorSetLayout set_layout = pipelines_->set_layout();
  VkDescriptorSetAllocateInfo dsai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  dsai.descriptorPool = descriptor_pool_;
  dsai.descriptorSetCount = 1;
  dsai.pSetLayouts = &set_layout;
  VkDescriptorSet set;
  VK_CHECK(vkAllocateDescriptorSets(ctx_.device(), &dsai, &set));
  VkDescriptorBufferInfo infos[] = {{frame_buffer.handle(), 0, VK_WHOLE_SIZE},
                                    {gpu_scene.lights().handle(), 0, VK_WHOLE_SIZE},
                                    {gpu_scene.materials().handle(), 0, VK_WHOLE_SIZE},
                                    {gpu_scene.face_normals().handle(), 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[4];
  for (uint32_t i = 0; i < 4; ++i) {
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;  // bindings 0..3 in gpu_types.h order
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = i == gpu::kBindingFrame ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                                       : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(ctx_.device(), 4, writes, 0, nullptr);

  ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
    for (const vk::Image& color : colors)
      image_barrier(cmd, color.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    image_barrier(cmd, depth.handle(), VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    vkCmdResetQueryPool(cmd, timestamps_, 0, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);

    std::vector<VkRenderingAttachmentInfo> color_atts;
    for (const vk::Image& color : colors) {
      VkRenderingAttachmentInfo att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      att.imageView = color.view();
      att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      att.clearValue.color = {{0.0f, 0.0f, 0.0f, 0.0f}};  // alpha 0: not covered; AOVs 0 where nothing is drawn
      color_atts.push_back(att);
    }
    VkRenderingAttachmentInfo depth_att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth_att.imageView = depth.view();
    depth_att.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth_att.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth_att.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth_att.clearValue.depthStencil = {0.0f, 0};  // reversed depth: 0 is infinitely far
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {uint32_t(width), uint32_t(height)}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = uint32_t(color_atts.size());
    ri.pColorAttachments = color_atts.data();
    ri.pDepthAttachment = &depth_att;
    vkCmdBeginRendering(cmd, &ri);

    VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, {uint32_t(width), uint32_t(height)}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_->layout(), 0, 1, &set, 0, nullptr);
    for (int m = 0; m < kShadingModelCount; ++m) {
      if (!pipelines[m]) continue;
      const bool flat = ShadingModel(m) == ShadingModel::Flat;
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[m]);
      VkDeviceSize offset = 0;
      VkBuffer vb = flat ? gpu_scene.flat_vertices().handle() : gpu_scene.smooth_vertices().handle();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
      if (!flat) vkCmdBindIndexBuffer(cmd, gpu_scene.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
      for (const DrawItem& d : gpu_scene.draws()) {
        if (d.model != ShadingModel(m)) continue;
        vkCmdSetCullMode(cmd, d.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        gpu::DrawConstants dc{d.material, d.first_triangle};
        vkCmdPushConstants(cmd, pipelines_->layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(dc), &dc);
        if (flat)
          vkCmdDraw(cmd, d.index_count, 1, uint32_t(d.vertex_offset), 0);
        else
          vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, 0);
      }
    }
    vkCmdEndRendering(cmd);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps_, 1);

    for (size_t a = 0; a < colors.size(); ++a) {
      if (in_place_readback_)
        image_barrier(cmd, colors[a].handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
      else
        record_copy_to_buffer(cmd, colors[a].handle(), readbacks[a].handle(), width, height);
    }
  });

  uint64_t ticks[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(ctx_.device(), timestamps_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  result.gpu_draw_ms = double(ticks[1] - ticks[0]) * ctx_.properties().limits.timestampPeriod * 1e-6;
  result.pipelines_created = pipelines_->created_count();
  result.pipeline_creation_ms = pipelines_->creation_ms();

  result.image = read_attachments(colors, readbacks, width, height);
  return result;
}

}  // namespace vkphong
