#include "vk/buffer.h"

#include <string>

#include "util/error.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong::vk {

Buffer::Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage)
    : size_(size) {
  VkDevice device = ctx.device();
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = size;
  bci.usage = usage;
  bci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(device, &bci, nullptr, buffer_.put({device})));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device, buffer_, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(
      req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;  // owned only once allocated (a failed call leaves it undefined)
  VkResult r = vkAllocateMemory(device, &mai, nullptr, &memory);
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    fail(ErrorKind::Device, "out of memory allocating a " + std::to_string(size) + "-byte buffer");
  VK_CHECK(r);
  memory_ = UniqueMemory(memory, {device});
  VK_CHECK(vkBindBufferMemory(device, buffer_, memory_, 0));
  VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

}  // namespace vkphong::vk
