// One owner for each Vulkan object that is not a vk::Buffer or vk::Image: a
// move-only handle that destroys it when it goes out of scope, so every path
// (a constructor that throws half way included) destroys what was created and
// no class writes a destructor of vkDestroy* calls. Members are destroyed in
// reverse order of declaration: declare a parent before its children.
//
//   vk::UniqueFence fence;
//   VK_CHECK(vkCreateFence(device, &info, nullptr, fence.put({device})));
#pragma once

#include <utility>

#include <vulkan/vulkan.h>

namespace vkphong::vk {

template <class Handle, class Deleter>
class Unique {
 public:
  Unique() = default;
  Unique(Handle handle, Deleter deleter) : handle_(handle), deleter_(deleter) {}
  ~Unique() { reset(); }
  Unique(Unique&& other) noexcept : handle_(other.release()), deleter_(other.deleter_) {}
  Unique& operator=(Unique&& other) noexcept {
    if (this != &other) {
      reset();
      deleter_ = other.deleter_;
      handle_ = other.release();
    }
    return *this;
  }
  Unique(const Unique&) = delete;
  Unique& operator=(const Unique&) = delete;

  Handle get() const { return handle_; }
  // Passed as the handle it holds (vkCmd* arguments, `if (pool)`); never a
  // transfer of ownership.
  operator Handle() const { return handle_; }
  // For the (count, pointer) arguments of one handle: vkWaitForFences(device, 1, fence.address(), ...).
  const Handle* address() const { return &handle_; }
  // The output parameter of a vkCreate*/vkAllocate* call: destroys what is
  // held, then owns what the call writes, destroyed with `deleter`.
  Handle* put(Deleter deleter) {
    reset();
    deleter_ = deleter;
    return &handle_;
  }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) deleter_(release());
  }

 private:
  Handle release() { return std::exchange(handle_, Handle(VK_NULL_HANDLE)); }
  Handle handle_ = VK_NULL_HANDLE;
  Deleter deleter_{};
};

// An object of a device: vkDestroyX(device, x, nullptr).
template <class Handle, auto Destroy>
struct DeviceChildDeleter {
  VkDevice device = VK_NULL_HANDLE;
  void operator()(Handle h) const { Destroy(device, h, nullptr); }
};
template <class Handle, auto Destroy>
using UniqueDeviceChild = Unique<Handle, DeviceChildDeleter<Handle, Destroy>>;

using UniqueFence = UniqueDeviceChild<VkFence, vkDestroyFence>;
using UniqueQueryPool = UniqueDeviceChild<VkQueryPool, vkDestroyQueryPool>;
using UniqueDescriptorPool = UniqueDeviceChild<VkDescriptorPool, vkDestroyDescriptorPool>;  // frees its sets
using UniqueDescriptorSetLayout = UniqueDeviceChild<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniquePipelineLayout = UniqueDeviceChild<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipeline = UniqueDeviceChild<VkPipeline, vkDestroyPipeline>;
using UniquePipelineCache = UniqueDeviceChild<VkPipelineCache, vkDestroyPipelineCache>;
using UniqueShaderModule = UniqueDeviceChild<VkShaderModule, vkDestroyShaderModule>;
using UniqueCommandPool = UniqueDeviceChild<VkCommandPool, vkDestroyCommandPool>;
using UniqueSampler = UniqueDeviceChild<VkSampler, vkDestroySampler>;
using UniqueImageView = UniqueDeviceChild<VkImageView, vkDestroyImageView>;
using UniqueRawImage = UniqueDeviceChild<VkImage, vkDestroyImage>;     // the handle alone: vk::Image adds
using UniqueRawBuffer = UniqueDeviceChild<VkBuffer, vkDestroyBuffer>;  // memory (and a view) to these
using UniqueMemory = UniqueDeviceChild<VkDeviceMemory, vkFreeMemory>;

// A command buffer goes back to the pool it came from.
struct CommandBufferDeleter {
  VkDevice device = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  void operator()(VkCommandBuffer cmd) const { vkFreeCommandBuffers(device, pool, 1, &cmd); }
};
using UniqueCommandBuffer = Unique<VkCommandBuffer, CommandBufferDeleter>;

struct InstanceDeleter {
  void operator()(VkInstance instance) const { vkDestroyInstance(instance, nullptr); }
};
using UniqueInstance = Unique<VkInstance, InstanceDeleter>;

struct DeviceDeleter {
  void operator()(VkDevice device) const { vkDestroyDevice(device, nullptr); }
};
using UniqueDevice = Unique<VkDevice, DeviceDeleter>;

// An extension's object: destroyed through the function the instance returned.
struct DebugMessengerDeleter {
  VkInstance instance = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy = nullptr;
  void operator()(VkDebugUtilsMessengerEXT m) const { destroy(instance, m, nullptr); }
};
using UniqueDebugMessenger = Unique<VkDebugUtilsMessengerEXT, DebugMessengerDeleter>;

}  // namespace vkphong::vk
