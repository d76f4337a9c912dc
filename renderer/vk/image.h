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
  VkDeviceSize subresource_offset() const { return offset_; }  // of mapped()'s first byte in memory()
  VkDeviceMemory memory() const { return memory_; }
  VkDeviceSize memory_size() const { return memory_size_; }  // bytes of memory(), bound at offset 0
  bool linear() const { return linear_; }
  uint32_t memory_type() const { return memory_type_; }

 private:
  // Move-only, by its members, destroyed in reverse: the view, the image, its memory.
  UniqueMemory memory_;
  UniqueRawImage image_;
  UniqueImageView view_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  void* mapped_ = nullptr;
  VkDeviceSize row_pitch_ = 0;
  VkDeviceSize memory_size_ = 0, offset_ = 0;
  uint32_t memory_type_ = 0;
  bool linear_ = false;
};

// A transfer-destination buffer bound to a linear image's own memory. The
// image (in VK_IMAGE_LAYOUT_GENERAL, where linear images and buffers alias
// consistently) is then cleared by vkCmdFillBuffer, which lavapipe runs as a
// memset, where a render-pass clear of RGBA32F copies 16 bytes per pixel
// (docs/performance.md, "The clear"). Empty (!*this) when the device cannot
// bind such a buffer to that memory; the caller then clears the image itself.
class ImageMemoryAlias {
 public:
  ImageMemoryAlias() = default;
  ImageMemoryAlias(const Context& ctx, const Image& image);

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }  // a multiple of 4, as vkCmdFillBuffer needs
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  UniqueRawBuffer buffer_;  // move-only through its handle
  VkDeviceSize size_ = 0;
};

}  // namespace vkphong::vk
