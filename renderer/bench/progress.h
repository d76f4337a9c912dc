// The bench's progress line on stderr: "bench: [3/12] sphere:20000 phong 1920x1080",
// rewritten in place on a terminal, a line a step elsewhere (CI logs).
#pragma once

#include <cstddef>
#include <string>

#include "scene/scene.h"  // ShadingModel, to_string

namespace vkphong::bench {

class BenchProgress {
 public:
  BenchProgress(bool enabled, size_t total);
  // The next step: `sweep` is "NAME=VALUE", or "" without a sweep.
  void step(const std::string& label, ShadingModel model, int width, int height, const std::string& sweep);
  void finish() const;  // ends the terminal's line

 private:
  bool enabled_, tty_;
  size_t total_, done_ = 0;
};

}  // namespace vkphong::bench
