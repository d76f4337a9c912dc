// A VkBuffer with its own memory. vkphong runs on lavapipe, where all memory is
// host memory, so every buffer is host-visible and coherent: uploads are a
// memcpy and readback needs no staging copy.
#pragma once

#include <cstddef>
#include <cstring>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace vkphong::vk {

class Context;

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage);  // move-only, by its members

  // A buffer holding `data` (at least 16 bytes, so empty arrays still bind).
  template <class T>
  static Buffer with_data(const Context& ctx, const std::vector<T>& data, VkBufferUsageFlags usage) {
    VkDeviceSize bytes = data.size() * sizeof(T);
    Buffer b(ctx, bytes < 16 ? 16 : bytes, usage);
    if (bytes) std::memcpy(b.mapped(), data.data(), bytes);
    return b;
  }

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  UniqueMemory memory_;  // freed (and so unmapped) after the buffer is destroyed
  UniqueRawBuffer buffer_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace vkphong::vk
