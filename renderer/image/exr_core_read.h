// The common EXR read without OpenEXR's C++ frame buffer: a single-part
// scanline file of 32-bit float channels whose data window is its display
// window (every render vkphong writes) is decoded with OpenEXRCore, block by
// block on every core, straight into the interleaved Image. The C++ path
// converts each sample through a byte-wise call (Xdr::read): measured on a
// 1080p RGBA ZIP render, 0.16 s of CPU there, 0.10 s here.
#pragma once

#include <optional>
#include <string>

#include "image/image.h"

namespace vkphong {

// The image with read_exr's channel order (R, G, B, A first, then by name),
// or nullopt for any other file and for any failure: read_exr then reads it
// the C++ way, which says what is wrong with it. Never prints.
std::optional<Image> read_exr_float_scanlines(const std::string& path);

}  // namespace vkphong
