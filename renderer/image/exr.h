// OpenEXR output (the renderer's primary result) and input (tests, reference
// comparisons). Scanline files, ZIP compression, display window (0,0)-(w-1,h-1).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"

namespace vkphong {

struct ExrWriteOptions {
  bool half = false;  // 16-bit HALF channels instead of 32-bit FLOAT
  // String header attributes, e.g. {"vkphong:shading","phong"}. Names of the
  // standard attributes ("channels", "compression", ...) are rejected.
  std::vector<std::pair<std::string, std::string>> attributes;
};

struct ExrWriteReport {
  size_t clamped_to_half_max = 0;  // finite samples beyond +-65504 written as +-65504
  size_t non_finite = 0;           // always 0 on return: NaN/Inf input throws instead
};

// Writes `image` atomically (see atomic_file.h). Throws Error(Input) for a
// malformed image (size mismatch, duplicate or empty channel names, NaN or
// Inf samples) before any file is created, Error(Io) if the file cannot be
// written.
ExrWriteReport write_exr(const std::string& path, const Image& image, const ExrWriteOptions& options);
// The file's bytes, for an OutputSet (atomic_file.h); `path` names it in messages.
std::vector<unsigned char> encode_exr(const std::string& path, const Image& image, const ExrWriteOptions& options,
                                      ExrWriteReport& report);

// Reads every channel of a scanline or tiled file (part 0), converting any
// pixel type to float. The image covers the display window; a data window
// inside it is placed at its offset and the rest is 0. Channel order:
// R, G, B, A first (those present), then the others sorted by name in byte
// order (which is also the order of the file's channel list).
// Throws Error(Io) if the file cannot be opened, Error(Input) if it is not a
// readable OpenEXR image; the message names the path.
Image read_exr(const std::string& path);

// All attributes of type string in the header of part 0.
std::map<std::string, std::string> read_exr_string_attributes(const std::string& path);

}  // namespace vkphong
