// An 8-bit sRGB PNG preview of a linear image, for looking at results
// without an EXR viewer. Not a faithful copy: a tone curve (tonemap.h) brings
// the values into [0, 1].
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "image/tonemap.h"

namespace vkphong {

// Writes R,G,B (or Y as grey in all three) scaled by 2^exposure_ev, through
// the tone curve (per pixel for Neutral, per channel for Clamp) and encoded
// with the exact piecewise sRGB transfer function, rounded to nearest. If the image has an "A" channel the PNG is RGBA with
// A as linear alpha (clamped, not exposed), otherwise RGB. Written atomically.
// Throws Error(Input) for an image without R,G,B or Y channels or with
// NaN/Inf in a channel used, Error(Usage) for a non-finite exposure,
// Error(Io) if the file cannot be written.
void write_png_preview(const std::string& path, const Image& image, double exposure_ev, ToneCurve curve);
// The same bytes, for an OutputSet (atomic_file.h); `path` names it in messages.
std::vector<unsigned char> encode_png_preview(const std::string& path, const Image& image, double exposure_ev,
                                              ToneCurve curve);

// `rgb` (width*height*3 bytes, row 0 at the top) as 8-bit RGB PNG bytes, for an OutputSet.
// Throws Error(Input) for a size mismatch.
std::vector<unsigned char> encode_png_rgb8(const std::string& path, int width, int height,
                                           const std::vector<unsigned char>& rgb);

// The 8-bit sRGB code of a linear value already scaled by the exposure.
unsigned char linear_to_srgb8(double linear);

}  // namespace vkphong
