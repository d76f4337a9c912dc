#include "scene/image_decode.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include <jpeglib.h>
#include <png.h>
#include <webp/decode.h>

#include "util/error.h"

namespace vkphong {
namespace {

[[noreturn]] void corrupt(const char* format, const std::string& why) {
  fail(ErrorKind::Input, std::string("the ") + format + " data cannot be decoded (" + why + ")");
}

void check_dimensions(const char* format, uint64_t w, uint64_t h, uint64_t max_pixels) {
  if (w == 0 || h == 0) corrupt(format, "it has no pixels");
  if (w > (1u << 24) || h > (1u << 24) || w * h > max_pixels)
    fail(ErrorKind::Input, std::string("a ") + format + " of " + std::to_string(w) + " x " + std::to_string(h) +
                               " pixels is past the limit of " + std::to_string(max_pixels) + " pixels an image");
}

// --- PNG. libpng reports errors by longjmp: everything that must survive one
// lives in PngState (the caller's frame), none of it in png_decode's locals.
struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  const unsigned char* bytes = nullptr;
  size_t size = 0, at = 0;
  uint64_t max_pixels = 0;
  const ImageDestination* dest = nullptr;
  std::vector<png_bytep> rows;
  char error[200] = "";
  bool too_large = false;
  uint32_t width = 0, height = 0;
  ~PngState() { png_destroy_read_struct(&png, &info, nullptr); }
};

void png_read(png_structp png, png_bytep out, png_size_t length) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (length > s->size - s->at) png_error(png, "the data ends early");
  std::memcpy(out, s->bytes + s->at, length);
  s->at += length;
}

void png_fail(png_structp png, png_const_charp msg) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(s->error, sizeof s->error, "%s", msg);
  png_longjmp(png, 1);
}

void png_quiet(png_structp, png_const_charp) {}

bool png_decode(PngState& s) {
  if (setjmp(png_jmpbuf(s.png))) return false;
  png_set_read_fn(s.png, &s, png_read);
  png_set_user_limits(s.png, 1u << 24, 1u << 24);
  png_read_info(s.png, s.info);
  s.width = png_get_image_width(s.png, s.info);
  s.height = png_get_image_height(s.png, s.info);
  if (uint64_t(s.width) * s.height > s.max_pixels) {
    s.too_large = true;
    return false;
  }
  png_set_expand(s.png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
  png_set_strip_16(s.png);
  png_set_gray_to_rgb(s.png);
  png_set_add_alpha(s.png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(s.png);
  png_read_update_info(s.png, s.info);
  if (png_get_rowbytes(s.png, s.info) != size_t(s.width) * 4) png_error(s.png, "unexpected row layout");
  size_t pitch = 0;
  uint8_t* out = (*s.dest)(int(s.width), int(s.height), pitch);
  if (!out) return true;  // the size was all the caller wanted
  s.rows.resize(s.height);
  for (uint32_t y = 0; y < s.height; ++y) s.rows[y] = out + size_t(y) * pitch;
  png_read_image(s.png, s.rows.data());
  png_read_end(s.png, nullptr);
  return true;
}

void decode_png(const unsigned char* bytes, size_t size, uint64_t max_pixels, const ImageDestination& dest) {
  PngState s;
  s.bytes = bytes;
  s.size = size;
  s.max_pixels = max_pixels;
  s.dest = &dest;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, png_fail, png_quiet);
  if (!s.png || !(s.info = png_create_info_struct(s.png))) throw std::bad_alloc();
  if (!png_decode(s)) {
    if (s.too_large) check_dimensions("PNG", s.width, s.height, max_pixels);
    corrupt("PNG", s.error);
  }
}

// --- JPEG: the same shape, libjpeg's error_exit longjmps to JpegState::jump.
struct JpegError {
  jpeg_error_mgr mgr;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

struct JpegState {
  jpeg_decompress_struct info;
  JpegError err;
  bool created = false;
  bool too_large = false;
  uint64_t max_pixels = 0;
  const ImageDestination* dest = nullptr;  // null: the header's size is all that is wanted
  ~JpegState() {
    if (created) jpeg_destroy_decompress(&info);
  }
};

void jpeg_fail(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

void jpeg_quiet(j_common_ptr, int) {}

bool jpeg_decode(JpegState& s, const unsigned char* bytes, size_t size) {
  if (setjmp(s.err.jump)) return false;
  jpeg_create_decompress(&s.info);
  s.created = true;
  jpeg_mem_src(&s.info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&s.info, TRUE);
  if (uint64_t(s.info.image_width) * s.info.image_height > s.max_pixels) {
    s.too_large = true;
    return false;
  }
  if (!s.dest) return true;  // the size: jpeg_start_decompress would read a progressive file whole
  const bool cmyk = s.info.jpeg_color_space == JCS_CMYK || s.info.jpeg_color_space == JCS_YCCK;
  s.info.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
  jpeg_start_decompress(&s.info);
  const size_t w = s.info.output_width, h = s.info.output_height;
  if (s.info.output_components != 4) {
    std::snprintf(s.err.message, sizeof s.err.message, "unexpected colour layout");
    return false;
  }
  size_t pitch = 0;
  uint8_t* out = (*s.dest)(int(w), int(h), pitch);
  if (!out) return true;  // the size was all the caller wanted
  while (s.info.output_scanline < h) {
    JSAMPROW row = out + size_t(s.info.output_scanline) * pitch;
    jpeg_read_scanlines(&s.info, &row, 1);
  }
  jpeg_finish_decompress(&s.info);
  if (cmyk) {
    // Adobe's CMYK JPEGs store inverted values: R = C * K / 255 with C, K as read.
    for (size_t y = 0; y < h; ++y)
      for (uint8_t* c = out + y * pitch; c != out + y * pitch + w * 4; c += 4) {
        const unsigned k = c[3];
        c[0] = uint8_t(c[0] * k / 255);
        c[1] = uint8_t(c[1] * k / 255);
        c[2] = uint8_t(c[2] * k / 255);
        c[3] = 255;
      }
  }
  return true;
}

void decode_jpeg(const unsigned char* bytes, size_t size, uint64_t max_pixels, const ImageDestination* dest,
                 int* width = nullptr, int* height = nullptr) {
  JpegState s;
  s.max_pixels = max_pixels;
  s.dest = dest;
  s.info.err = jpeg_std_error(&s.err.mgr);
  s.err.mgr.error_exit = jpeg_fail;
  s.err.mgr.emit_message = jpeg_quiet;
  if (!jpeg_decode(s, bytes, size)) {
    if (s.too_large) check_dimensions("JPEG", s.info.image_width, s.info.image_height, max_pixels);
    corrupt("JPEG", s.err.message);
  }
  if (width) *width = int(s.info.image_width);
  if (height) *height = int(s.info.image_height);
}

void decode_webp(const unsigned char* bytes, size_t size, uint64_t max_pixels, const ImageDestination& dest) {
  int w = 0, h = 0;
  if (!WebPGetInfo(bytes, size, &w, &h)) corrupt("WebP", "its header is invalid");
  check_dimensions("WebP", uint64_t(w), uint64_t(h), max_pixels);
  size_t pitch = 0;
  uint8_t* out = dest(w, h, pitch);
  if (!out) return;
  if (!WebPDecodeRGBAInto(bytes, size, out, pitch * size_t(h), int(pitch))) corrupt("WebP", "its data is corrupt");
}

}  // namespace

ImageFormat sniff_image(const unsigned char* b, size_t n) {
  auto starts = [&](const char* magic, size_t len) { return n >= len && std::memcmp(b, magic, len) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return ImageFormat::Png;
  if (starts("\xFF\xD8\xFF", 3)) return ImageFormat::Jpeg;
  if (n >= 12 && starts("RIFF", 4) && std::memcmp(b + 8, "WEBP", 4) == 0) return ImageFormat::Webp;
  if (starts("\xABKTX 20\xBB", 8)) return ImageFormat::Ktx2;
  if (starts("GIF8", 4)) return ImageFormat::Gif;
  if (starts("BM", 2)) return ImageFormat::Bmp;
  return ImageFormat::Unknown;
}

const char* image_format_name(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Webp: return "WebP";
    case ImageFormat::Ktx2: return "KTX2";
    case ImageFormat::Gif: return "GIF";
    case ImageFormat::Bmp: return "BMP";
    case ImageFormat::Unknown: break;
  }
  return "an unknown format";
}

void decode_image_to(const unsigned char* bytes, size_t size, uint64_t max_pixels, const ImageDestination& dest) {
  switch (sniff_image(bytes, size)) {
    case ImageFormat::Png: return decode_png(bytes, size, max_pixels, dest);
    case ImageFormat::Jpeg: return decode_jpeg(bytes, size, max_pixels, &dest);
    case ImageFormat::Webp: return decode_webp(bytes, size, max_pixels, dest);
    default: fail(ErrorKind::Input, "not a PNG, JPEG or WebP image");
  }
}

DecodedImage decode_image_bytes(const unsigned char* bytes, size_t size, uint64_t max_pixels) {
  DecodedImage out;
  decode_image_to(bytes, size, max_pixels, [&](int w, int h, size_t& pitch) {
    out.width = w;
    out.height = h;
    out.rgba.resize(size_t(w) * size_t(h) * 4);
    pitch = size_t(w) * 4;
    return out.rgba.data();
  });
  return out;
}

void read_image_size(const unsigned char* bytes, size_t size, uint64_t max_pixels, int& width, int& height) {
  if (sniff_image(bytes, size) == ImageFormat::Jpeg) return decode_jpeg(bytes, size, max_pixels, nullptr, &width, &height);
  decode_image_to(bytes, size, max_pixels, [&](int w, int h, size_t&) -> uint8_t* {
    width = w;
    height = h;
    return nullptr;
  });
}

}  // namespace vkphong
