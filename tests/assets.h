// Where the third-party test assets live: $VKPHONG_ASSETS if set, else
// <repo>/../shared/assets. nullopt when the directory does not exist, so tests
// can skip with a clear message instead of failing.
#pragma once

#include <optional>
#include <string>

namespace vkphong::test {

std::optional<std::string> assets_dir();

// The files of support added later (../shared/assets-next, or $VKPHONG_ASSETS_NEXT):
// tests of that support read them from here, the same way.
std::optional<std::string> assets_next_dir();

}  // namespace vkphong::test
