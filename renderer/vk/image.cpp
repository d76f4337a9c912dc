#include "vk/image.h"

#include <string>
#include <utility>

#include "vk/check.h"
#include "vk/context.h"
#include "vk/memory.h"

namespace vkphong::vk {

Image::Image(const Context& ctx, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, bool host_readable, VkSampleCountFlagBits samples)
    : format_(format) {
  VkDevice device = ctx.device();
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {width, height, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = samples;
  ici.tiling = host_readable ? VK_IMAGE_TILING_LINEAR : VK_IMAGE_TILING_OPTIMAL;
  ici.usage = usage;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device, &ici, nullptr, image_.put({device})));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, image_, &req);
  memory_ = allocate_device_memory(
      ctx, req,
      host_readable ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                    : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
      "a " + std::to_string(width) + "x" + std::to_string(height) + " image", &memory_type_);
  VK_CHECK(vkBindImageMemory(device, image_, memory_, 0));
  memory_size_ = req.size;
  linear_ = host_readable;
  if (host_readable) {
    VkImageSubresource sub{aspect, 0, 0};
    VkSubresourceLayout layout;
    vkGetImageSubresourceLayout(device, image_, &sub, &layout);
    row_pitch_ = layout.rowPitch;
    void* base = nullptr;
    VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &base));
    offset_ = layout.offset;
    mapped_ = static_cast<char*>(base) + layout.offset;
  }
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = image_;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {aspect, 0, 1, 0, 1};
  VK_CHECK(vkCreateImageView(device, &vci, nullptr, view_.put({device})));
}

bool Image::host_readable_attachment_supported(const Context& ctx, VkFormat format) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return (p.linearTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) != 0;
}

ImageMemoryAlias::ImageMemoryAlias(const Context& ctx, const Image& image) {
  if (!image.linear() || !image.memory()) return;  // an optimal-tiling image's bytes are not a buffer's
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = image.memory_size() / 4 * 4;
  bci.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  // Owned from creation, so a failed bind (VK_CHECK throws) destroys it too.
  UniqueRawBuffer buffer;
  VK_CHECK(vkCreateBuffer(ctx.device(), &bci, nullptr, buffer.put({ctx.device()})));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  if (!(req.memoryTypeBits & (1u << image.memory_type())) || req.size > image.memory_size()) return;
  VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, image.memory(), 0));
  buffer_ = std::move(buffer);
  size_ = bci.size;
}

}  // namespace vkphong::vk
