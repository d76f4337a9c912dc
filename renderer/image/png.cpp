#include "image/png.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include "image/atomic_file.h"
#include "util/error.h"

#include <zlib.h>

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


}  // namespace

namespace {

void put_u32(std::vector<unsigned char>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

void put_chunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, size_t size) {
  put_u32(out, static_cast<uint32_t>(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<uint32_t>(crc32(0L, out.data() + start, static_cast<uInt>(size + 4))));
}

// An 8-bit RGB or RGBA PNG: each row "Sub"-filtered, deflated by zlib at a fast
// level. Written here rather than with stb_image_write, whose deflate took
// ~50 ms for a 1024x768 preview (zlib: a fraction of that).
std::vector<unsigned char> encode_png(const std::vector<unsigned char>& pixels, int width, int height, int comp,
                                      const std::string& path) {
  const size_t row = size_t(width) * comp;
  std::vector<unsigned char> filtered((row + 1) * height);
  for (int y = 0; y < height; ++y) {
    const unsigned char* src = pixels.data() + y * row;
    unsigned char* dst = filtered.data() + y * (row + 1);
    dst[0] = 1;  // Sub: each byte minus the same channel of the pixel to its left
    for (size_t i = 0; i < row; ++i) dst[1 + i] = static_cast<unsigned char>(src[i] - (i >= size_t(comp) ? src[i - comp] : 0));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(filtered.size()));
  std::vector<unsigned char> packed(packed_size);
  if (compress2(packed.data(), &packed_size, filtered.data(), static_cast<uLong>(filtered.size()), 3) != Z_OK)
    fail(ErrorKind::Io, "cannot write " + path + ": PNG compression failed");

  std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  put_u32(ihdr, static_cast<uint32_t>(width));
  put_u32(ihdr, static_cast<uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, static_cast<unsigned char>(comp == 4 ? 6 : 2), 0, 0, 0});  // 8-bit RGBA / RGB
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  put_chunk(out, "IDAT", packed.data(), packed_size);
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

// linear_to_srgb8 without a pow per sample: the 255 linear values where the
// 8-bit code steps up, found by bisection on linear_to_srgb8 itself, so every
// input maps to exactly the code the formula gives (it is monotonic).
class Srgb8Encoder {
 public:
  Srgb8Encoder() {
    for (int k = 1; k <= 255; ++k) {
      double lo = 0.0, hi = 1.0;  // linear_to_srgb8(lo) < k <= linear_to_srgb8(hi)
      for (int i = 0; i < 64; ++i) {
        const double mid = 0.5 * (lo + hi);
        (linear_to_srgb8(mid) >= k ? hi : lo) = mid;
      }
      steps_[k - 1] = hi;
    }
  }
  unsigned char operator()(double v) const {
    return static_cast<unsigned char>(std::upper_bound(steps_, steps_ + 255, v) - steps_);
  }

 private:
  double steps_[255];
};

}  // namespace

std::vector<unsigned char> encode_png_preview(const std::string& path, const Image& image, double exposure_ev,
                                              ToneCurve curve) {
  static const Srgb8Encoder encode;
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
    LinearRgb linear;
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(px[rgb[c]])) ++non_finite;
      linear[c] = px[rgb[c]] * scale;
    }
    if (curve != ToneCurve::Clamp) linear = apply_tone_curve(curve, linear);  // the encoder clamps
    for (int c = 0; c < 3; ++c) rgba[i * comp + c] = encode(linear[c]);
    if (alpha >= 0) {
      if (!std::isfinite(px[alpha])) ++non_finite;
      rgba[i * comp + 3] = linear_to_8(px[alpha]);
    }
  }
  if (non_finite > 0)
    fail(ErrorKind::Input, "image holds " + std::to_string(non_finite) +
                               " non-finite values, not writing " + path);

  return encode_png(rgba, image.width, image.height, comp, path);
}

void write_png_preview(const std::string& path, const Image& image, double exposure_ev, ToneCurve curve) {
  write_bytes_atomically(path, encode_png_preview(path, image, exposure_ev, curve));
}

std::vector<unsigned char> encode_png_rgb8(const std::string& path, int width, int height,
                                           const std::vector<unsigned char>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != size_t(width) * size_t(height) * 3)
    fail(ErrorKind::Input, "malformed RGB8 image, not writing " + path);
  return encode_png(rgb, width, height, 3, path);
}

}  // namespace vkphong
