#include "frame/render_target.h"

#include "util/error.h"
#include "vk/context.h"

namespace vkphong {

VkFormat vk_color_format(ColorFormat format, int components) {
  const bool half = format == ColorFormat::Rgba16f;
  if (components == 1) return half ? VK_FORMAT_R16_SFLOAT : VK_FORMAT_R32_SFLOAT;
  if (components == 2) return half ? VK_FORMAT_R16G16_SFLOAT : VK_FORMAT_R32G32_SFLOAT;
  return half ? VK_FORMAT_R16G16B16A16_SFLOAT : VK_FORMAT_R32G32B32A32_SFLOAT;
}

size_t color_bytes_per_component(ColorFormat format) { return format == ColorFormat::Rgba16f ? 2 : 4; }

const char* to_string(ColorFormat format) { return format == ColorFormat::Rgba16f ? "rgba16f" : "rgba32f"; }

std::optional<ColorFormat> parse_color_format(const std::string& name) {
  if (name == "rgba32f") return ColorFormat::Rgba32f;
  if (name == "rgba16f") return ColorFormat::Rgba16f;
  return std::nullopt;
}

VkSampleCountFlags supported_sample_counts(const vk::Context& ctx, ColorFormat color) {
  const VkPhysicalDeviceLimits& limits = ctx.properties().limits;
  VkSampleCountFlags counts = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
  constexpr VkImageUsageFlags kColor = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  for (auto [format, usage] : {std::pair{vk_color_format(color, 4), kColor}, std::pair{vk_color_format(color, 1), kColor},
                               std::pair{kDepthFormat, VkImageUsageFlags(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)}}) {
    VkImageFormatProperties p{};
    if (vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device(), format, VK_IMAGE_TYPE_2D,
                                                 VK_IMAGE_TILING_OPTIMAL, usage, 0, &p) != VK_SUCCESS)
      return VK_SAMPLE_COUNT_1_BIT;
    counts &= p.sampleCounts;
  }
  return counts | VK_SAMPLE_COUNT_1_BIT;
}

std::string describe_sample_counts(VkSampleCountFlags counts) {
  std::string out;
  for (uint32_t bit = 1; bit <= 64; bit <<= 1)
    if (counts & bit) out += (out.empty() ? "" : ", ") + std::to_string(bit);
  return out;
}

VkSampleCountFlagBits checked_sample_count(const vk::Context& ctx, ColorFormat color, int samples) {
  const VkSampleCountFlags counts = supported_sample_counts(ctx, color);
  // A power of two from 1 to 64 is a VkSampleCountFlagBits; anything else never is.
  const bool power_of_two = samples >= 1 && samples <= 64 && (samples & (samples - 1)) == 0;
  if (!power_of_two || !(counts & uint32_t(samples)))
    fail(ErrorKind::Device, "--samples " + std::to_string(samples) + ": " + ctx.device_name() + " renders " +
                                to_string(color) + " with " + describe_sample_counts(counts) + " sample(s) only");
  return VkSampleCountFlagBits(samples);
}

}  // namespace vkphong
