// Texture images from untrusted bytes: PNG (libpng), JPEG (libjpeg-turbo) and
// WebP (libwebp), maintained decoders made for hostile input (stb_image is
// not). The format is told by the bytes (not a mimeType), the dimensions are
// read and checked against a pixel limit before anything is decoded, and every
// decoder failure is an Error, never a longjmp or abort through our code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vkphong {

enum class ImageFormat { Unknown, Png, Jpeg, Webp, Ktx2, Gif, Bmp };

ImageFormat sniff_image(const unsigned char* bytes, size_t size);
const char* image_format_name(ImageFormat f);

// Formats decode_image_bytes reads.
inline bool decodable(ImageFormat f) { return f == ImageFormat::Png || f == ImageFormat::Jpeg || f == ImageFormat::Webp; }

struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, rows top to bottom
};

// Decodes a PNG, JPEG or WebP to 8-bit RGBA (16-bit samples keep their high
// byte; grey, palette and missing alpha expanded). An Error (ErrorKind::Input)
// without a prefix ("a PNG of 40000 x 40000 pixels is past the limit ...",
// "the JPEG data is corrupt: ...") when the bytes are not a decodable image
// or have more than `max_pixels` pixels.
DecodedImage decode_image_bytes(const unsigned char* bytes, size_t size, uint64_t max_pixels);

}  // namespace vkphong
