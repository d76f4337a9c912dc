// Device memory for one buffer or image: the allocation, its failure named.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace vkphong::vk {
class Context;

// Memory of `req` in a type with `properties`; `*type` receives the type's index.
// Error(ErrorKind::Device) "out of memory allocating WHAT" when the device or
// the host has none left (`what`: "a 640x480 image", "a 4096-byte buffer").
UniqueMemory allocate_device_memory(const Context& ctx, const VkMemoryRequirements& req,
                                    VkMemoryPropertyFlags properties, const std::string& what,
                                    uint32_t* type = nullptr);

}  // namespace vkphong::vk
