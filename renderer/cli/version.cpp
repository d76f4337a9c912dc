#include "cli/version.h"

#include <cstdio>
#include <exception>

#include "build_info.h"  // generated at build time by cmake/build_info.cmake
#include "vk/context.h"

namespace vkphong::cli {

int version_command() {
  std::printf("vkphong %s\n", VKPHONG_VERSION);
  if (*VKPHONG_GIT_COMMIT)
    std::printf("commit: %s (%s)\n", VKPHONG_GIT_COMMIT, VKPHONG_GIT_DESCRIBE);
  else
    std::printf("commit: unknown (not built from a git checkout)\n");
  // The device a render would choose, by the same code (vk::Context, without
  // the validation layer): a few ms on lavapipe, nothing is rendered. No device
  // is not an error here: --version still answers.
  try {
    vk::ContextOptions options;
    options.validation = false;
    const vk::Context context(options);
    const auto& p = context.properties();
    std::printf("Vulkan device: %s, driver %s, Vulkan %u.%u.%u\n", p.deviceName, context.driver_info().c_str(),
                VK_API_VERSION_MAJOR(p.apiVersion), VK_API_VERSION_MINOR(p.apiVersion),
                VK_API_VERSION_PATCH(p.apiVersion));
  } catch (const std::exception& e) {
    std::printf("Vulkan device: none (%s)\n", e.what());
  }
  return 0;
}

}  // namespace vkphong::cli
