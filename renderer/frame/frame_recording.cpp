// PreparedFrame's command buffer, recorded once: the clears, the deferred
// passes, the forward draws and the readback, between the frame's queries.
#include <tuple>
#include <vector>

#include "frame/attachment_readback.h"
#include "frame/draw_recorder.h"
#include "frame/frame_clears.h"
#include "frame/gpu_scene.h"
#include "frame/prepared_frame.h"
#include "frame/reduced_normals_pass.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {

using vk::image_barrier;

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
// resolved into colors_), loading or clearing them as `color_op`/`depth_op` say.
void PreparedFrame::begin_forward_rendering(VkCommandBuffer cmd, VkAttachmentLoadOp color_op,
                                            VkAttachmentLoadOp depth_op) const {
  std::vector<VkRenderingAttachmentInfo> color_atts;
  for (size_t a = 0; a < colors_.size(); ++a) {
    VkRenderingAttachmentInfo att{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    att.imageView = colors_[a].view();
    att.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    att.loadOp = color_op;
    att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att.clearValue.color = attachment_clear_value(attachments_, a);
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
  depth_att.loadOp = depth_op;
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
  VkAttachmentLoadOp color_op = VK_ATTACHMENT_LOAD_OP_LOAD, depth_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  if (reduced_) record_deferred_start(cmd);
  else std::tie(color_op, depth_op) = record_clears(cmd);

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
  begin_forward_rendering(cmd, color_op, depth_op);
  recorder.forward_draws(pipelines, deferred_model_, eye);
  vkCmdEndRendering(cmd);
  if (statistics_) vkCmdEndQuery(cmd, statistics_, 0);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, timestamps_, 1);
  record_readback(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
}

}  // namespace vkphong
