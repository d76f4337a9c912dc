// An in-memory floating-point image with named channels: the one pixel
// container shared by the EXR reader/writer, the PNG preview and the tests.
#pragma once

#include <cassert>
#include <cstddef>
#include <string>
#include <vector>

namespace vkphong {

struct Image {
  int width = 0, height = 0;
  // Channel names in the order their samples are interleaved, e.g.
  // {"R","G","B","A"}, {"R","G","B","A","normal.X",...} or {"Y"}.
  std::vector<std::string> channels;
  // Interleaved samples: pixels[(y*width + x)*channels.size() + c].
  // Row 0 is the TOP of the image (as in EXR with INCREASING_Y and in PNG).
  std::vector<float> pixels;

  // Index of the named channel, or -1 if the image has no such channel.
  int channel_index(const std::string& name) const {
    for (size_t i = 0; i < channels.size(); ++i)
      if (channels[i] == name) return static_cast<int>(i);
    return -1;
  }

  float at(int x, int y, int c) const {
    assert(x >= 0 && x < width && y >= 0 && y < height && c >= 0 &&
           static_cast<size_t>(c) < channels.size());
    return pixels[(static_cast<size_t>(y) * width + x) * channels.size() + c];
  }
};

}  // namespace vkphong
