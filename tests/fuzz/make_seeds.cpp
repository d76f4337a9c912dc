// Writes the fuzzers' generated seeds into DIR (tools/fuzz.sh runs it; nothing
// it writes is committed): PNG, JPEG and WebP corner cases made with the real
// encoders (8- and 16-bit, grey, 1 x 1, odd sizes, low and high JPEG quality),
// into DIR/images/ for image_fuzzer, and glTF files that carry them (data:
// URIs, a GLB with an image bufferView) or Draco / meshopt geometry, into
// DIR/gltf/ for loader_fuzzer.   Usage: make_seeds DIR
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "encoded_fixtures.h"

namespace {

using nlohmann::json;
using vkphong::test::Bytes;
namespace t = vkphong::test;

void put(const std::string& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}
void put(const std::string& path, const std::string& s) { put(path, Bytes(s.begin(), s.end())); }

std::vector<uint8_t> pixels(int w, int h) {
  std::vector<uint8_t> p(size_t(w) * h * 4);
  for (size_t i = 0; i < p.size(); ++i) p[i] = uint8_t(i * 37 + (i >> 3));
  return p;
}

std::string uri(const Bytes& b, const char* mime) { return std::string("data:") + mime + ";base64," + t::base64(b); }

// The triangle of tests/fuzz/make_corpus.py with a base colour texture.
json textured(const json& image) {
  const Bytes bin = t::triangle_bytes();
  return {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
          {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 2}}}, {"indices", 1}, {"material", 0}}}}}}},
          {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
          {"textures", {{{"source", 0}}}}, {"images", json::array({image})},
          {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                         {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}},
                         {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}}}},
          {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}},
                           {{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 24}}}},
          {"buffers", {{{"byteLength", 68}, {"uri", uri(bin, "application/octet-stream")}}}}};
}

Bytes glb(json doc, const Bytes& image) {
  // Buffer 0 (textured()'s data: URI) becomes the BIN chunk: the triangle's 68 bytes and the image after them.
  Bytes bin = t::triangle_bytes();
  bin.insert(bin.end(), image.begin(), image.end());
  while (bin.size() % 4) bin.push_back(0);
  doc["buffers"][0] = {{"byteLength", bin.size()}};
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 68}, {"byteLength", image.size()}});
  doc["images"][0] = {{"bufferView", 3}, {"mimeType", "image/png"}};
  return t::glb_bytes(doc, bin);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir + "/images");
  std::filesystem::create_directories(dir + "/gltf");
  struct Image {
    std::string name;
    Bytes bytes;
    const char* mime;
  };
  std::vector<Image> images = {
      {"rgba8.png", t::encode_png(5, 3, pixels(5, 3)), "image/png"},
      {"rgba16.png", t::encode_png(3, 2, pixels(3, 2), 16), "image/png"},
      {"grey8.png", t::encode_png(7, 1, pixels(7, 1), 8, true), "image/png"},
      {"grey16.png", t::encode_png(1, 1, pixels(1, 1), 16, true), "image/png"},
      {"q95.jpg", t::encode_jpeg(17, 9, pixels(17, 9), 95), "image/jpeg"},
      {"q10.jpg", t::encode_jpeg(8, 8, pixels(8, 8), 10), "image/jpeg"},
      {"one.jpg", t::encode_jpeg(1, 1, pixels(1, 1), 50), "image/jpeg"},
      {"lossless.webp", t::encode_webp_lossless(6, 5, pixels(6, 5)), "image/webp"},
      {"one.webp", t::encode_webp_lossless(1, 1, pixels(1, 1)), "image/webp"},
  };
  for (const Image& i : images) {
    put(dir + "/images/" + i.name, i.bytes);
    put(dir + "/gltf/" + i.name + ".gltf", textured({{"uri", uri(i.bytes, i.mime)}}).dump());
  }
  put(dir + "/gltf/image-view.glb", glb(textured({{"uri", "x"}}), images[0].bytes));

  const std::vector<glm::vec3> quad = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const std::vector<uint32_t> tris = {0, 1, 2, 0, 2, 3};
  const Bytes draco = t::encode_draco(quad, tris);
  json d = {{"asset", {{"version", "2.0"}}}, {"extensionsUsed", {"KHR_draco_mesh_compression"}},
            {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1},
                                         {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}}}}}}}},
            {"accessors", {{{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}, {{"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}}}},
            {"bufferViews", {{{"buffer", 0}, {"byteLength", draco.size()}}}},
            {"buffers", {{{"byteLength", draco.size()}, {"uri", uri(draco, "application/octet-stream")}}}}};
  put(dir + "/gltf/draco.gltf", d.dump());

  const Bytes v = t::encode_meshopt_vertices(quad.data(), quad.size(), 12);
  const Bytes i = t::encode_meshopt_triangles(tris, quad.size());
  Bytes packed = v;
  while (packed.size() % 4) packed.push_back(0);
  const size_t io = packed.size();
  packed.insert(packed.end(), i.begin(), i.end());
  auto ext = [](size_t off, size_t len, size_t stride, size_t count, const char* mode) {
    return json{{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", off}, {"byteLength", len}, {"byteStride", stride}, {"count", count}, {"mode", mode}}}};
  };
  json m = {{"asset", {{"version", "2.0"}}}, {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                           {{"bufferView", 1}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}}}},
            {"bufferViews", {{{"buffer", 1}, {"byteLength", 48}, {"byteStride", 12}, {"extensions", ext(0, v.size(), 12, 4, "ATTRIBUTES")}},
                             {{"buffer", 1}, {"byteOffset", 48}, {"byteLength", 24}, {"extensions", ext(io, i.size(), 4, 6, "TRIANGLES")}}}},
            {"buffers", {{{"byteLength", packed.size()}, {"uri", uri(packed, "application/octet-stream")}},
                         {{"byteLength", 72}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}}};
  put(dir + "/gltf/meshopt.gltf", m.dump());
  return 0;
}
