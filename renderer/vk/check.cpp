#include "vk/check.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "util/error.h"

namespace vkphong::vk {

const char* result_name(VkResult r) {
  switch (r) {
#define CASE(x) case x: return #x;
    CASE(VK_SUCCESS) CASE(VK_NOT_READY) CASE(VK_TIMEOUT) CASE(VK_INCOMPLETE)
    CASE(VK_ERROR_OUT_OF_HOST_MEMORY) CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    CASE(VK_ERROR_INITIALIZATION_FAILED) CASE(VK_ERROR_DEVICE_LOST)
    CASE(VK_ERROR_MEMORY_MAP_FAILED) CASE(VK_ERROR_LAYER_NOT_PRESENT)
    CASE(VK_ERROR_EXTENSION_NOT_PRESENT) CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    CASE(VK_ERROR_INCOMPATIBLE_DRIVER) CASE(VK_ERROR_TOO_MANY_OBJECTS)
    CASE(VK_ERROR_FORMAT_NOT_SUPPORTED) CASE(VK_ERROR_FRAGMENTED_POOL)
    CASE(VK_ERROR_OUT_OF_POOL_MEMORY) CASE(VK_ERROR_UNKNOWN)
#undef CASE
    default: return "VkResult(unknown)";
  }
}

void check_failed(VkResult r, const char* call, const char* file, int line) {
  // Running out of memory is the user's problem to solve (a smaller --size, fewer
  // samples, a smaller scene), not an internal error: one line, no abort.
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) {
    std::string what = call;
    what = what.substr(0, what.find('('));
    fail(ErrorKind::Device, std::string(r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "the Vulkan device" : "the host") +
                                " ran out of memory (" + what + " returned " + result_name(r) +
                                "): try a smaller --size or fewer --samples");
  }
  std::fprintf(stderr, "vkphong: internal error: %s returned %s at %s:%d\n", call, result_name(r), file, line);
  std::abort();
}

}  // namespace vkphong::vk
