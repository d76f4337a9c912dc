// For Vulkan calls that must not fail on a working device: an always-on check
// (also in release builds) that names the call site and the VkResult, then aborts.
// Failures a user can cause (no device, out of memory) are thrown as vkphong::Error.
#pragma once

#include <vulkan/vulkan.h>

namespace vkphong::vk {

const char* result_name(VkResult r);
[[noreturn]] void check_failed(VkResult r, const char* call, const char* file, int line);

}  // namespace vkphong::vk

#define VK_CHECK(call)                                                             \
  do {                                                                             \
    VkResult vk_check_result_ = (call);                                            \
    if (vk_check_result_ != VK_SUCCESS)                                            \
      ::vkphong::vk::check_failed(vk_check_result_, #call, __FILE__, __LINE__);    \
  } while (0)
