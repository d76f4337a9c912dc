#include "vk/image.h"

#include <string>
#include <utility>

#include "util/error.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong::vk {

Image::Image(const Context& ctx, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
             VkImageAspectFlags aspect, bool host_readable, VkSampleCountFlagBits samples)
    : device_(ctx.device()), format_(format) {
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
  VK_CHECK(vkCreateImage(device_, &ici, nullptr, &image_));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image_, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(
      req.memoryTypeBits, host_readable ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                        : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkResult r = vkAllocateMemory(device_, &mai, nullptr, &memory_);
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) {
    reset();
    fail(ErrorKind::Device, "out of memory allocating a " + std::to_string(width) + "x" +
                                std::to_string(height) + " image");
  }
  VK_CHECK(r);
  VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));
  memory_size_ = req.size;
  memory_type_ = mai.memoryTypeIndex;
  linear_ = host_readable;
  if (host_readable) {
    VkImageSubresource sub{aspect, 0, 0};
    VkSubresourceLayout layout;
    vkGetImageSubresourceLayout(device_, image_, &sub, &layout);
    row_pitch_ = layout.rowPitch;
    void* base = nullptr;
    VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &base));
    offset_ = layout.offset;
    mapped_ = static_cast<char*>(base) + layout.offset;
  }
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = image_;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {aspect, 0, 1, 0, 1};
  VK_CHECK(vkCreateImageView(device_, &vci, nullptr, &view_));
}

bool Image::host_readable_attachment_supported(const Context& ctx, VkFormat format) {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &p);
  return (p.linearTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) != 0;
}

Image::~Image() { reset(); }

Image::Image(Image&& o) noexcept { *this = std::move(o); }

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    format_ = o.format_;
    mapped_ = std::exchange(o.mapped_, nullptr);
    row_pitch_ = o.row_pitch_;
    memory_size_ = o.memory_size_;
    offset_ = o.offset_;
    memory_type_ = o.memory_type_;
    linear_ = o.linear_;
  }
  return *this;
}

void Image::reset() {
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

ImageMemoryAlias::ImageMemoryAlias(const Context& ctx, const Image& image) {
  if (!image.linear() || !image.memory()) return;  // an optimal-tiling image's bytes are not a buffer's
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = image.memory_size() / 4 * 4;
  bci.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(ctx.device(), &bci, nullptr, &buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  if (!(req.memoryTypeBits & (1u << image.memory_type())) || req.size > image.memory_size()) {
    vkDestroyBuffer(ctx.device(), buffer, nullptr);
    return;
  }
  VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, image.memory(), 0));
  device_ = ctx.device();
  buffer_ = buffer;
  size_ = bci.size;
}

ImageMemoryAlias::~ImageMemoryAlias() {
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
}

ImageMemoryAlias::ImageMemoryAlias(ImageMemoryAlias&& o) noexcept { *this = std::move(o); }

ImageMemoryAlias& ImageMemoryAlias::operator=(ImageMemoryAlias&& o) noexcept {
  if (this != &o) {
    if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    size_ = std::exchange(o.size_, 0);
  }
  return *this;
}

}  // namespace vkphong::vk
