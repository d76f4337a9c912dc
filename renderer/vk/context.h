// The Vulkan instance, the chosen device (a CPU device, i.e. lavapipe, by
// default) and its one graphics queue. Headless: no window-system extensions.
// Owns everything it creates; several contexts may live in one process.
#pragma once

#include <memory>
#include <string>

#include <vulkan/vulkan.h>

#include "vk/handle.h"
#include "vk/validation_log.h"

namespace vkphong::vk {

struct ContextOptions {
  // Enable VK_LAYER_KHRONOS_validation and count its messages. Default: on when
  // the environment sets VKPHONG_VALIDATION=1 (the tests do).
  bool validation = validation_requested_by_environment();
  // Prefer a device of this type; lavapipe reports VK_PHYSICAL_DEVICE_TYPE_CPU.
  VkPhysicalDeviceType preferred_type = VK_PHYSICAL_DEVICE_TYPE_CPU;

  static bool validation_requested_by_environment();
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_.get(); }
  VkQueue queue() const { return queue_; }
  VkCommandPool command_pool() const { return command_pool_.get(); }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  std::string driver_info() const { return driver_info_; }
  // Whether the lighting may run in 16- or 64-bit floats here (enabled when supported).
  bool has_float16() const { return float16_; }
  bool has_float64() const { return float64_; }
  bool has_pipeline_statistics() const { return pipeline_statistics_; }
  bool has_independent_blend() const { return independent_blend_; }

  // The validation layer's messages (warnings and errors), also those it gives
  // while this Context is destroyed (leaked objects): check the log after.
  std::shared_ptr<const ValidationLog> validation_log() const { return log_; }
  bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

  // Records with `record`, submits, and waits for the fence.
  template <class F>
  void submit_and_wait(F&& record) const {
    UniqueCommandBuffer cmd = begin_one_time();  // freed on every path, after the fence
    record(cmd.get());
    end_and_wait(cmd.get());
  }

 private:
  void create_instance(bool validation);
  void read_properties();
  void create_device(uint32_t queue_family);
  UniqueCommandBuffer begin_one_time() const;
  void end_and_wait(VkCommandBuffer cmd) const;
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT*, void*);

  // Destroyed in reverse order: the pool, the device (the layer reports leaks
  // there, so the messenger and the log outlive it), the messenger, the instance.
  std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
  UniqueInstance instance_;
  UniqueDebugMessenger messenger_;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  UniqueDevice device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  UniqueCommandPool command_pool_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::string driver_info_;
  bool float16_ = false, float64_ = false, pipeline_statistics_ = false, independent_blend_ = false;
};

}  // namespace vkphong::vk
