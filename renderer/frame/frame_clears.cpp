// The clear strategy of PreparedFrame: how the attachments start (once) and how
// each frame clears its render area (a fill of the image's memory, a transfer
// clear, or the render pass's own clear, whichever is cheaper where).
#include "frame/frame_clears.h"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "frame/prepared_frame.h"
#include "frame/render_area.h"
#include "frame/render_target.h"
#include "vk/barrier.h"
#include "vk/context.h"

namespace vkphong {
namespace {

using vk::image_barrier;

// Where a colour image rests between frames: what record() leaves it in.
VkImageLayout resting_layout(bool msaa_image, bool in_place_readback) {
  if (msaa_image) return VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  return in_place_readback ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
}

constexpr VkImageSubresourceRange kColorRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
constexpr VkClearColorValue kClearColor{{0.0f, 0.0f, 0.0f, 0.0f}};  // alpha 0: not covered; AOVs 0 where nothing is drawn
constexpr VkClearColorValue kUncoveredRed{{-0.0f, 0.0f, 0.0f, 0.0f}};  // the R plane carrying coverage in its sign

// As attachment_clear_value(), the 32-bit pattern of a fill (two half-float
// pixels per dword in RGBA16F's planes).
uint32_t clear_bits(AttachmentLayout layout, size_t a, ColorFormat format) {
  if (!(layout.coverage_in_sign && a == 0)) return 0u;
  return format == ColorFormat::Rgba16f ? 0x80008000u : kUncoveredRedBits;
}
// Whether a frame clears attachment `a` of `layout`: all but the G, B pair
// beside an R plane that carries coverage, which the readback takes only where
// a fragment was drawn (every fragment writes R, G and B), 0 elsewhere.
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

// Depth before a frame: the render pass clears a part of the image (it returns
// LOAD_OP_CLEAR for it; nothing reads depth outside the area), a transfer clear
// the whole image (LOAD_OP_LOAD).
VkAttachmentLoadOp record_depth_clear(VkCommandBuffer cmd, VkImage depth, bool whole) {
  constexpr VkPipelineStageFlags2 kDepthStages =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  constexpr VkAccessFlags2 kDepthAccess =
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  if (!whole) {
    image_barrier(cmd, depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, kDepthStages,
                  kDepthAccess);
    return VK_ATTACHMENT_LOAD_OP_CLEAR;
  }
  // The whole image, before the render pass: with nothing drawn, lavapipe runs
  // a render pass's clears after the last timestamp.
  image_barrier(cmd, depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const VkClearDepthStencilValue far{0.0f, 0};  // reversed depth: 0 is infinitely far
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
  vkCmdClearDepthStencilImage(cmd, depth, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far, 1, &range);
  image_barrier(cmd, depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                kDepthStages, kDepthAccess);
  return VK_ATTACHMENT_LOAD_OP_LOAD;
}

}  // namespace

const VkClearColorValue& attachment_clear_value(AttachmentLayout layout, size_t a) {
  return layout.coverage_in_sign && a == 0 ? kUncoveredRed : kClearColor;
}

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
          clear_color_image(cmd, color.handle(), attachment_clear_value(attachments_, a), rest,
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
      clear_color_image(cmd, image.handle(), attachment_clear_value(attachments_, a), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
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
  loads.depth = record_depth_clear(cmd, depth_.handle(), whole);
  return loads;
}

}  // namespace vkphong
