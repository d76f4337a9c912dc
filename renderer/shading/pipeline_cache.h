// A VkPipelineCache kept on disk between runs (under $XDG_CACHE_HOME/vkphong,
// else ~/.cache/vkphong), one file per device (named by its pipelineCacheUUID).
// The file is vkphong's own header (magic, payload size, CRC-32) followed by the
// driver's data; a missing, truncated, corrupt or foreign file is ignored with a
// warning and rebuilt, never trusted.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/handle.h"

namespace vkphong {
namespace vk { class Context; }

class PipelineCache {
 public:
  // No path: an in-memory cache that is never saved.
  PipelineCache(const vk::Context& ctx, std::optional<std::string> path, std::vector<std::string>* warnings);
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  VkPipelineCache handle() const { return cache_; }
  bool loaded() const { return loaded_; }  // a valid file was read
  // Writes the cache back (atomically) when it holds more than was loaded;
  // failures are warnings, not errors.
  void save(std::vector<std::string>* warnings) const;

  // $XDG_CACHE_HOME/vkphong/pipelines-<uuid>.bin, or under $HOME/.cache; none if neither is set.
  static std::optional<std::string> default_path(const vk::Context& ctx);
  // Whether `blob` (driver data) was made by this device: the Vulkan cache header's vendor, device and UUID.
  static bool matches_device(const std::vector<unsigned char>& blob, const VkPhysicalDeviceProperties& props,
                             std::string* why);

 private:
  const vk::Context& ctx_;
  std::optional<std::string> path_;
  vk::UniquePipelineCache cache_;
  bool loaded_ = false;
  size_t loaded_bytes_ = 0;
};

}  // namespace vkphong
