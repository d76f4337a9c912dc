// A 2D VkImage with its memory and one view: the colour and depth attachments.
// A host-readable image is linear and mapped, so the CPU reads the rendered
// pixels in place (on lavapipe every image lives in host memory anyway).
#pragma once

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace vkphong::vk {

class Context;

class Image {
 public:
  Image() = default;
  Image(const Context& ctx, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
        VkImageAspectFlags aspect, bool host_readable = false,
        VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);  // > 1: an MSAA attachment

  // Whether `format` can be a linear, host-visible colour attachment here.
  static bool host_readable_attachment_supported(const Context& ctx, VkFormat format);

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  const void* mapped() const { return mapped_; }       // host-readable images only
  VkDeviceSize row_pitch() const { return row_pitch_; }  // bytes between rows of mapped()

 private:
  // Move-only, by its members, destroyed in reverse: the view, the image, its memory.
  UniqueMemory memory_;
  UniqueRawImage image_;
  UniqueImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  void* mapped_ = nullptr;
  VkDeviceSize row_pitch_ = 0;
};

}  // namespace vkphong::vk
