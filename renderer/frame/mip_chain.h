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

}  // namespace vkphong
