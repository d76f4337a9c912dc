// The loader limits the fuzzer and the crash replay test use: small enough that
// an input asking for the maximum stays far inside -rss_limit_mb=2048 (the
// defaults, 1 GiB of geometry, would make every such input an "out of memory"
// finding), otherwise the loader's defaults.
#pragma once

#include "scene/gltf_loader.h"

namespace vkphong::fuzz {

inline LoadOptions options() {
  LoadOptions o;
  o.max_geometry_bytes = size_t(64) << 20;
  o.max_node_instances = size_t(1) << 16;
  o.max_file_bytes = size_t(64) << 20;
  o.max_image_pixels = uint64_t(1) << 22;  // 16 MiB of RGBA: far below -rss_limit_mb
  o.max_image_file_bytes = uint64_t(16) << 20;
  return o;
}

}  // namespace vkphong::fuzz
