#include "vk/buffer.h"

#include <string>

#include "vk/check.h"
#include "vk/context.h"
#include "vk/memory.h"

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
  memory_ = allocate_device_memory(ctx, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                   "a " + std::to_string(size) + "-byte buffer");
  VK_CHECK(vkBindBufferMemory(device, buffer_, memory_, 0));
  VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

}  // namespace vkphong::vk
