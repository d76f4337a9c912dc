// What the frame renders into, as Vulkan sees it: the colour format and the
// MSAA sample count of RenderSettings, checked against what the device can do.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "shading/render_settings.h"

namespace vkphong {
namespace vk { class Context; }

inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
inline constexpr float kHalfFloatMax = 65504.0f;  // the largest finite RGBA16F value

// An attachment of `components` channels (1: a plane of the planar beauty,
// 2: its G and B pair, 4: RGBA; shading/attachments.h) in the colour format's precision.
VkFormat vk_color_format(ColorFormat format, int components);
size_t color_bytes_per_component(ColorFormat format);  // 4 or 2
const char* to_string(ColorFormat format);          // "rgba32f", "rgba16f"
std::optional<ColorFormat> parse_color_format(const std::string& name);

// The sample counts (bit mask) the device renders with `color` (both its 4- and
// 1-channel formats) + kDepthFormat: framebufferColor/DepthSampleCounts and the
// formats' optimal-tiling sampleCounts.
VkSampleCountFlags supported_sample_counts(const vk::Context& ctx, ColorFormat color);
// `samples` as a flag bit; fails (ErrorKind::Device, one line naming the
// supported counts) when the device cannot render with it.
VkSampleCountFlagBits checked_sample_count(const vk::Context& ctx, ColorFormat color, int samples);
// "1, 4": for messages.
std::string describe_sample_counts(VkSampleCountFlags counts);

}  // namespace vkphong
