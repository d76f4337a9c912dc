// What a frame's colour attachments are cleared to (the clear strategy itself,
// PreparedFrame::prepare_attachments and record_clears, is in frame_clears.cpp).
#pragma once

#include <cstddef>

#include <vulkan/vulkan.h>

#include "shading/attachments.h"

namespace vkphong {

// What attachment `a` of `layout` is cleared to: 0 everywhere (alpha 0: not
// covered), but -0.0 in the R plane that carries coverage in its sign.
const VkClearColorValue& attachment_clear_value(AttachmentLayout layout, size_t a);

}  // namespace vkphong
