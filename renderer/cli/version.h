// vkphong --version: the version, the git commit it was built from, and the
// Vulkan device and driver a render would use.
#pragma once

namespace vkphong::cli {

int version_command();

}  // namespace vkphong::cli
