// The lecture's grey-level scale ("escala de color", imágenes en niveles de
// gris): one channel Y, the Rec. 709 / sRGB luminance of the linear R, G, B.
#pragma once

#include "image/image.h"

namespace vkphong {

inline constexpr double kLumaR = 0.2126, kLumaG = 0.7152, kLumaB = 0.0722;

// Y in place of R, G, B and A; every other channel (AOV layers) is kept.
Image to_luminance(const Image& rgb);

}  // namespace vkphong
