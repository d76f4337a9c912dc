// A texture's full mip chain, made on the CPU: each level a box filter of
// the one before with exact coverage weights, so odd (non-power-of-two) sizes
// average every texel (5 -> 2 weighs the middle texel half into each output;
// a bilinear 2:1 blit skips it), and the last level, 1x1, is the mean of the
// whole image. sRGB-encoded texels are averaged as linear values (decode,
// average, encode to the nearest 8-bit code); linear data (UNORM) as they are.
// Each level is filtered from the previous one kept in float, so rounding
// happens once per level, not compounded down the chain. Alpha is linear.
// Sizes follow Vulkan: level k is max(1, floor(w / 2^k)) x max(1, floor(h / 2^k)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vkphong {

struct MipLevel {
  int width = 1, height = 1;
  std::vector<uint8_t> rgba;  // width x height x 4, rows top to bottom
};

// The number of levels of a full chain: floor(log2(max(w, h))) + 1.
uint32_t full_mip_levels(int width, int height);

// Levels 1 .. full_mip_levels - 1 of the RGBA8 image (level 0 is the image itself).
std::vector<MipLevel> mip_chain(int width, int height, const std::vector<uint8_t>& rgba, bool srgb);

// Where one level's RGBA8 texels go: `row_pitch` bytes from a row to the next
// (an image's mapped memory, frame/gpu_textures.cpp, or a MipLevel's vector).
struct MipLevelView {
  int width = 1, height = 1;
  uint8_t* data = nullptr;
  size_t row_pitch = 0;
};

// The same chain written into `levels` (levels 1 .. levels.size(), each of the
// size above), read from `rgba` (`rgba_pitch` bytes from a row to the next;
// 0: width x 4): no copy of any level.
// Each texel written holds `stored`'s channels of the RGBA texel, in that
// order ({1, 2}: G then B, one byte each); every channel is filtered on its
// own, so a stored channel's bytes are those of the RGBA chain.
void mip_chain_into(int width, int height, const uint8_t* rgba, bool srgb, const std::vector<MipLevelView>& levels,
                    const std::vector<int>& stored = {0, 1, 2, 3}, size_t rgba_pitch = 0);

}  // namespace vkphong
