// The colour attachments back on the host: the copy recorded after the frame's
// draws, and the decoding of what was read into one interleaved float image.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "image/image.h"
#include "shading/attachments.h"
#include "shading/render_settings.h"
#include "vk/buffer.h"
#include "vk/image.h"

namespace vkphong {

// `image` (a colour attachment, COLOR_ATTACHMENT_OPTIMAL) copied into `buffer`
// and made visible to the host.
void record_copy_to_buffer(VkCommandBuffer cmd, VkImage image, VkBuffer buffer, int width, int height);

// The attachments as one interleaved image: R, G, B, A, then each AOV layer's
// named channels (attachments.h). Row 0 is the top row in every source.
// `readbacks` empty: the images are read in place (host-visible, linear).
Image read_attachments(const std::vector<vk::Image>& colors, const std::vector<vk::Buffer>& readbacks,
                       AttachmentLayout layout, int width, int height, ColorFormat format);

// Fails (ErrorKind::Input) if any value of an RGBA16F frame reached the
// half-float limit or is not finite.
void check_half_range(const Image& image);

}  // namespace vkphong
