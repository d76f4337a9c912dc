// For Vulkan calls that must not fail on a working device: an always-on check
// (also in release builds) that names the call site and the VkResult, then aborts,
// except for VK_ERROR_OUT_OF_{DEVICE,HOST}_MEMORY, which a user can cause
// (--size, --samples, a huge scene) and is thrown as vkphong::Error (ErrorKind::Device).
// Other failures a user can cause (no device) are thrown as vkphong::Error where they happen.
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
