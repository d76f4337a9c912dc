#include "assets.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace vkphong::test {

std::optional<std::string> assets_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("VKPHONG_ASSETS"); env && *env) {
    if (fs::is_directory(env, ec)) return std::string(env);
    return std::nullopt;  // set but absent: skip rather than silently use another copy
  }
  const fs::path fallback = fs::path(VKPHONG_SOURCE_DIR) / ".." / "shared" / "assets";
  if (fs::is_directory(fallback, ec)) return fs::weakly_canonical(fallback, ec).string();
  return std::nullopt;
}

std::optional<std::string> assets_next_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("VKPHONG_ASSETS_NEXT"); env && *env) {
    if (fs::is_directory(env, ec)) return std::string(env);
    return std::nullopt;
  }
  const fs::path fallback = fs::path(VKPHONG_SOURCE_DIR) / ".." / "shared" / "assets-next";
  if (fs::is_directory(fallback, ec)) return fs::weakly_canonical(fallback, ec).string();
  return std::nullopt;
}

}  // namespace vkphong::test
