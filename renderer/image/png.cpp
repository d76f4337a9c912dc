#include "image/png.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "image/atomic_file.h"
#include "util/error.h"

// stb writes through our callback into memory so that the bytes go out via
// write_bytes_atomically with checked I/O; stdio support is not needed.
// STATIC keeps the implementation private to this file.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace vkphong {

unsigned char linear_to_srgb8(double v) {
  v = std::clamp(v, 0.0, 1.0);  // also maps -0 to 0
  const double s = v < 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
}

namespace {

unsigned char linear_to_8(double v) {
  return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void write_png_preview(const std::string& path, const Image& image, double exposure_ev) {
  if (!std::isfinite(exposure_ev)) fail(ErrorKind::Usage, "exposure must be a finite number of stops");
  const size_t nc = image.channels.size();
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * nc)
    fail(ErrorKind::Input, "malformed image, not writing " + path);
  // stb takes the row stride as an int.
  if (static_cast<long long>(image.width) * 4 > INT_MAX / std::max(1, image.height))
    fail(ErrorKind::Input, "image too large for a PNG preview: " + path);

  int rgb[3] = {image.channel_index("R"), image.channel_index("G"), image.channel_index("B")};
  if (rgb[0] < 0 || rgb[1] < 0 || rgb[2] < 0) {
    const int y = image.channel_index("Y");
    if (y < 0) fail(ErrorKind::Input, "image has neither R,G,B nor Y channels, cannot write " + path);
    rgb[0] = rgb[1] = rgb[2] = y;
  }
  const int alpha = image.channel_index("A");
  const int comp = alpha >= 0 ? 4 : 3;

  const double scale = std::exp2(exposure_ev);
  const size_t count = static_cast<size_t>(image.width) * image.height;
  std::vector<unsigned char> rgba(count * comp);
  size_t non_finite = 0;
  for (size_t i = 0; i < count; ++i) {
    const float* px = &image.pixels[i * nc];
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(px[rgb[c]])) ++non_finite;
      rgba[i * comp + c] = linear_to_srgb8(px[rgb[c]] * scale);
    }
    if (alpha >= 0) {
      if (!std::isfinite(px[alpha])) ++non_finite;
      rgba[i * comp + 3] = linear_to_8(px[alpha]);
    }
  }
  if (non_finite > 0)
    fail(ErrorKind::Input, "image holds " + std::to_string(non_finite) +
                               " non-finite values, not writing " + path);

  std::vector<unsigned char> png;
  if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, comp, rgba.data(),
                              image.width * comp))
    fail(ErrorKind::Io, "cannot write " + path + ": PNG encoding failed");
  write_bytes_atomically(path, png);
}

}  // namespace vkphong
