#include "encoded_fixtures.h"

#include <csetjmp>
#include <cstdio>
#include <stdexcept>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <jpeglib.h>
#include <meshoptimizer.h>
#include <png.h>
#include <webp/encode.h>

namespace vkphong::test {

namespace {

void png_write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<Bytes*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void png_flush(png_structp) {}
void png_throw(png_structp, png_const_charp msg) { throw std::runtime_error(std::string("libpng: ") + msg); }

}  // namespace

Bytes encode_png(int width, int height, const std::vector<uint8_t>& rgba, int bits, bool grey) {
  Bytes out;
  // The writer only sees pixels we made: an error is a bug in the test, thrown through
  // libpng's C frames (which carry unwind tables on Debian's amd64).
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_throw, nullptr);
  png_infop info = png_create_info_struct(png);
  png_set_write_fn(png, &out, png_write_bytes, png_flush);
  const int channels = grey ? 1 : 4;
  png_set_IHDR(png, info, uint32_t(width), uint32_t(height), bits, grey ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<uint8_t> row(size_t(width) * channels * (bits / 8));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        const uint8_t v = rgba[(size_t(y) * width + x) * 4 + c];
        if (bits == 8) {
          row[size_t(x) * channels + c] = v;
        } else {  // big-endian 16-bit, v * 257
          row[(size_t(x) * channels + c) * 2] = v;
          row[(size_t(x) * channels + c) * 2 + 1] = v;
        }
      }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Bytes encode_jpeg(int width, int height, const std::vector<uint8_t>& rgba, int quality) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* mem = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &mem, &size);
  c.image_width = JDIMENSION(width);
  c.image_height = JDIMENSION(height);
  c.input_components = 4;
  c.in_color_space = JCS_EXT_RGBA;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, quality, TRUE);
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height) {
    JSAMPROW row = const_cast<uint8_t*>(rgba.data()) + size_t(c.next_scanline) * width * 4;
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  Bytes out(mem, mem + size);
  jpeg_destroy_compress(&c);
  free(mem);
  return out;
}

Bytes encode_webp_lossless(int width, int height, const std::vector<uint8_t>& rgba) {
  uint8_t* data = nullptr;
  const size_t n = WebPEncodeLosslessRGBA(rgba.data(), width, height, width * 4, &data);
  if (!n) throw std::runtime_error("WebPEncodeLosslessRGBA failed");
  Bytes out(data, data + n);
  WebPFree(data);
  return out;
}

Bytes encode_draco(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
  draco::Mesh mesh;
  mesh.set_num_points(uint32_t(positions.size()));
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  const int att = mesh.AddAttribute(ga, true, uint32_t(positions.size()));
  mesh.attribute(att)->set_unique_id(0);
  for (size_t i = 0; i < positions.size(); ++i)
    mesh.attribute(att)->SetAttributeValue(draco::AttributeValueIndex(uint32_t(i)), &positions[i][0]);
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    mesh.AddFace({draco::PointIndex(indices[t]), draco::PointIndex(indices[t + 1]), draco::PointIndex(indices[t + 2])});
  draco::Encoder encoder;
  encoder.SetSpeedOptions(5, 5);
  encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);  // keeps the point count (edgebreaker may split points)
  draco::EncoderBuffer buffer;
  const draco::Status s = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!s.ok()) throw std::runtime_error("draco: " + s.error_msg_string());
  return Bytes(buffer.data(), buffer.data() + buffer.size());
}

Bytes encode_meshopt_vertices(const void* vertices, size_t count, size_t stride) {
  Bytes out(meshopt_encodeVertexBufferBound(count, stride));
  out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), vertices, count, stride));
  return out;
}

Bytes encode_meshopt_triangles(const std::vector<uint32_t>& indices, size_t vertex_count) {
  Bytes out(meshopt_encodeIndexBufferBound(indices.size(), vertex_count));
  out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
  return out;
}

}  // namespace vkphong::test
