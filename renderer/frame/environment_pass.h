// The environment light on the device: the compute passes that turn an
// equirectangular map into shaders/environment.glsl's buffer (its SH9
// coefficients and one prefiltered lobe level per exponent), run once when a
// frame is prepared. Without an environment the buffer is a zero header only
// (bound, never read: kEnvironment is false).
#pragma once

#include <memory>

#include "image/environment_map.h"
#include "vk/buffer.h"

namespace vkphong {
namespace vk { class Context; }

class EnvironmentPass {
 public:
  // The top level's width: at most this (256: exponent (256/8)^2 = 1024) and
  // at most the map's width, a power of two, at least 8. 512 (exponent 4096)
  // took 0.65 s of device time for a 1024x512 map on lavapipe, more than the
  // whole 1024x768 render without it (docs/lighting.md): the top level is 3/4
  // of the work.
  static constexpr int kMaxTopWidth = 256;
  static int top_width(int map_width);
  static int level_count(int top_width);  // down to width 8 (exponent 1)

  EnvironmentPass(const vk::Context& ctx, const EnvironmentMap* map);
  VkBuffer buffer() const { return result_.handle(); }
  const void* mapped() const { return result_.mapped(); }  // host-visible: tests read it
  double prefilter_ms() const { return prefilter_ms_; }  // device time of the passes (timestamps); 0 without a map

 private:
  void run(const vk::Context& ctx, const EnvironmentMap& map);
  vk::Buffer source_, levels_, result_;
  double prefilter_ms_ = 0.0;
};

}  // namespace vkphong
