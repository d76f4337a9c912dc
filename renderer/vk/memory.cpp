#include "vk/memory.h"

#include "util/error.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong::vk {

UniqueMemory allocate_device_memory(const Context& ctx, const VkMemoryRequirements& req,
                                    VkMemoryPropertyFlags properties, const std::string& what, uint32_t* type) {
  VkDevice device = ctx.device();
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, properties);
  VkDeviceMemory memory = VK_NULL_HANDLE;  // owned only once allocated (a failed call leaves it undefined)
  const VkResult r = vkAllocateMemory(device, &mai, nullptr, &memory);
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    fail(ErrorKind::Device, "out of memory allocating " + what);
  VK_CHECK(r);
  if (type) *type = mai.memoryTypeIndex;
  return UniqueMemory(memory, {device});
}

}  // namespace vkphong::vk
