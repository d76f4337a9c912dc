// Texture images from untrusted bytes: PNG (libpng), JPEG (libjpeg-turbo) and
// WebP (libwebp), maintained decoders made for hostile input (stb_image is
// not). The format is told by the bytes (not a mimeType), the dimensions are
// read and checked against a pixel limit before anything is decoded, and every
// decoder failure is an Error, never a longjmp or abort through our code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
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

// Where a decoder writes: called once the header is read (dimensions checked)
// with the image's size, it returns the first row's memory and sets `row_pitch`
// (bytes from a row to the next, at least width x 4), or returns null to stop
// there (only the size was wanted). The decoder writes each row once, in place.
using ImageDestination = std::function<uint8_t*(int width, int height, size_t& row_pitch)>;

// decode_image_bytes into the destination's memory: the same texels, the same Errors.
void decode_image_to(const unsigned char* bytes, size_t size, uint64_t max_pixels, const ImageDestination& dest);

// The image's size from its header (checked against `max_pixels` as above),
// without decoding its texels: the rest of the data is not looked at.
void read_image_size(const unsigned char* bytes, size_t size, uint64_t max_pixels, int& width, int& height);

}  // namespace vkphong
