// The FLIP error map (flip.h) as a PNG in the magma colour map.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vkphong {

// The 8-bit sRGB colour of a FLIP error in [0, 1] (clamped; cyan if not finite).
std::array<unsigned char, 3> magma_colour(double e);

// PNG bytes of `error` (width * height values, row 0 at the top); `path` names it in messages.
std::vector<unsigned char> encode_flip_heatmap(const std::string& path, int width, int height,
                                               const std::vector<float>& error);

}  // namespace vkphong
