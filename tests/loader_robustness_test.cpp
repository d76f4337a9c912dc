// The loader classes of docs/robustness.md ("Where tinygltf was stricter than
// glTF", "Decoders", "Messages in the user's words"), each with a file this
// test writes: valid glTF that tinygltf refused renders, compressed geometry
// and PNG/JPEG/WebP images decode to the values encoded, hostile images are
// refused before a decoder sees them, and refusals say the true reason in the
// user's words. No Vulkan device needed.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "encoded_fixtures.h"
#include "gltf_writer.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::Bytes;

using test::triangle_bytes;

json triangle_doc(const Bytes& bin = triangle_bytes()) {
  return {{"asset", {{"version", "2.0"}}},
          {"scenes", {{{"nodes", {0}}}}},
          {"nodes", {{{"mesh", 0}}}},
          {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 2}}}, {"indices", 1}}}}}}},
          {"accessors",
           {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
            {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}},
            {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}}}},
          {"bufferViews",
           {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
            {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}},
            {{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 24}}}},
          {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bin)}}}}};
}

// The triangle with a base colour texture: textures[0] -> `texture` (its JSON).
json textured_doc(const json& images, const json& texture) {
  json d = triangle_doc();
  d["images"] = images;
  d["textures"] = {texture};
  d["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  d["meshes"][0]["primitives"][0]["material"] = 0;
  return d;
}

json data_image(const Bytes& b, const char* mime = "image/png") {
  return {{"uri", std::string("data:") + mime + ";base64," + test::base64(b)}};
}

// 4 x 2 pixels, all different.
std::vector<uint8_t> pattern() {
  std::vector<uint8_t> p(4 * 2 * 4);
  for (size_t i = 0; i < 8; ++i) {
    p[i * 4] = uint8_t(30 * i);
    p[i * 4 + 1] = uint8_t(255 - 20 * i);
    p[i * 4 + 2] = uint8_t(i * i * 3);
    p[i * 4 + 3] = uint8_t(255 - i);
  }
  return p;
}

class LoaderRobustness : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("robust"); }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  std::string write(const std::string& name, const json& doc) const {
    std::ofstream(file(name), std::ios::binary) << doc.dump();
    return file(name);
  }
  std::string write_bytes(const std::string& name, const Bytes& b) const {
    std::ofstream(file(name), std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
    return file(name);
  }
  // The one-line error for `path`, checked to be an Error naming the file, one printable line.
  std::string error_of(const std::string& path, const LoadOptions& options = {}) {
    try {
      load_gltf(path, options);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      for (unsigned char c : what) EXPECT_TRUE(c >= 0x20 && c < 0x7F) << "non-printable byte " << int(c) << ": " << what;
      return what;
    }
    ADD_FAILURE() << path << ": loaded, but should have been refused";
    return "";
  }
  static bool has_warning(const Scene& s, const std::vector<std::string>& parts) {
    for (const std::string& w : s.warnings)
      if (std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return w.find(p) != std::string::npos; }))
        return true;
    return false;
  }
  std::string dir_;
};

#define EXPECT_HAS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

// ------------------------------------------------ where tinygltf was stricter than glTF

TEST_F(LoaderRobustness, TextureWithoutSourceIsDrawnUntexturedWithAWarning) {
  const Scene s = load_gltf(write("nosource.gltf", textured_doc(json::array(), json::object())));
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 1);
  EXPECT_EQ(s.textures[0].rgba, (std::vector<uint8_t>{255, 255, 255, 255}));
  EXPECT_TRUE(has_warning(s, {"textures[0]", "untextured", "no image"}));
}

TEST_F(LoaderRobustness, BufferWithoutUriReadsAsZerosWithAWarning) {
  json d = triangle_doc();
  d["buffers"].push_back({{"byteLength", 12}});  // unused
  Scene s = load_gltf(write("unused.gltf", d));
  EXPECT_EQ(s.triangle_count(), 1u);
  EXPECT_TRUE(has_warning(s, {"buffers[1]", "no uri", "zeros"}));
  // Used: the positions are zeros (a degenerate triangle), not garbage or a crash.
  d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 12}});
  d["accessors"][0]["bufferView"] = 3;
  d["accessors"][0]["count"] = 1;
  d["accessors"][1] = {{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}};  // no bufferView: zeros
  s = load_gltf(write("used.gltf", d));
  ASSERT_EQ(s.primitives.size(), 1u);
  for (const glm::vec3& p : s.primitives[0].positions) EXPECT_EQ(p, glm::vec3(0.0f));
  EXPECT_EQ(s.primitives[0].indices, (std::vector<uint32_t>{0, 0, 0}));
}

TEST_F(LoaderRobustness, AccessorOfUnknownTypeIsAnErrorOnlyWhenRead) {
  json d = triangle_doc();
  d["accessors"].push_back({{"componentType", 5126}, {"count", 1}, {"type", "NotaVEC3"}});
  EXPECT_EQ(load_gltf(write("unused.gltf", d)).triangle_count(), 1u);
  d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 3;
  const std::string e = error_of(write("used.gltf", d));
  EXPECT_HAS(e, "accessors[3]");
  EXPECT_HAS(e, "NotaVEC3");
}

TEST_F(LoaderRobustness, NonBase64DataUriIsPercentDecoded) {
  json d = triangle_doc();
  std::string uri = "data:application/gltf-buffer,";
  for (unsigned char c : triangle_bytes()) {
    char hex[4];
    std::snprintf(hex, sizeof hex, "%%%02X", c);
    uri += hex;
  }
  d["buffers"][0]["uri"] = uri;
  const Scene s = load_gltf(write("percent.gltf", d));
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(s.primitives[0].positions[1], glm::vec3(1, 0, 0));
  d["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA!AAA";
  EXPECT_HAS(error_of(write("bad64.gltf", d)), "base64");
}

TEST_F(LoaderRobustness, GlbBinChunkMayBePaddedPastByteLength) {
  json d = triangle_doc();
  d["buffers"][0].erase("uri");
  d["buffers"][0]["byteLength"] = 66;  // the chunk holds 68: padding
  EXPECT_EQ(load_gltf(write_bytes("padded.glb", test::glb_bytes(d, triangle_bytes()))).triangle_count(), 1u);
  d["buffers"][0]["byteLength"] = 72;  // more than the chunk holds: refused, never read past it
  const std::string e = error_of(write_bytes("short.glb", test::glb_bytes(d, triangle_bytes())));
  EXPECT_HAS(e, "buffers[0]");
  EXPECT_HAS(e, "BIN chunk holds 68 bytes");
}

// ------------------------------------------------------------------- images

TEST_F(LoaderRobustness, PngJpegAndWebpDecodeToTheEncodedPixels) {
  const std::vector<uint8_t> px = pattern();
  struct Case {
    const char* name;
    Bytes bytes;
    int tolerance;
  };
  std::vector<uint8_t> flat(16 * 16 * 4);
  for (size_t i = 0; i < flat.size(); i += 4) flat[i] = 200, flat[i + 1] = 100, flat[i + 2] = 50, flat[i + 3] = 255;
  const Case cases[] = {{"png8", test::encode_png(4, 2, px), 0},
                        {"png16", test::encode_png(4, 2, px, 16), 0},
                        {"webp", test::encode_webp_lossless(4, 2, px), 0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Scene s = load_gltf(write(std::string(c.name) + ".gltf", textured_doc(json::array({data_image(c.bytes)}), {{"source", 0}})));
    ASSERT_EQ(s.textures.size(), 1u);
    ASSERT_EQ(s.textures[0].width, 4);
    ASSERT_EQ(s.textures[0].height, 2);
    EXPECT_EQ(s.textures[0].rgba, px);
  }
  // Grey PNG: R copied to G and B, opaque.
  Scene s = load_gltf(write("grey.gltf", textured_doc(json::array({data_image(test::encode_png(4, 2, px, 8, true))}), {{"source", 0}})));
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(s.textures[0].rgba[i * 4 + 1], px[i * 4]);
    EXPECT_EQ(s.textures[0].rgba[i * 4 + 3], 255);
  }
  // JPEG is lossy: a flat colour within 3 of what was encoded (quality 95, 8-bit DCT rounding).
  s = load_gltf(write("flat.gltf", textured_doc(json::array({data_image(test::encode_jpeg(16, 16, flat), "image/jpeg")}), {{"source", 0}})));
  ASSERT_EQ(s.textures[0].width, 16);
  for (size_t i = 0; i < flat.size(); ++i) EXPECT_NEAR(s.textures[0].rgba[i], flat[i], 3) << i;
}

TEST_F(LoaderRobustness, PixelLimitIsCheckedBeforeDecoding) {
  LoadOptions o;
  o.max_image_pixels = 7;  // the 4 x 2 images below have 8
  const std::vector<uint8_t> px = pattern();
  std::vector<uint8_t> px16(4 * 2 * 4, 128);
  for (const auto& [name, bytes] : {std::pair{"png", test::encode_png(4, 2, px)}, std::pair{"jpeg", test::encode_jpeg(4, 2, px16)},
                                    std::pair{"webp", test::encode_webp_lossless(4, 2, px)}}) {
    SCOPED_TRACE(name);
    const std::string e = error_of(write(std::string(name) + ".gltf", textured_doc(json::array({data_image(bytes)}), {{"source", 0}})), o);
    EXPECT_HAS(e, "images[0]");
    EXPECT_HAS(e, "4 x 2 pixels is past the limit of 7");
  }
}

TEST_F(LoaderRobustness, CorruptImagesAreErrorsUnknownFormatsAWarning) {
  Bytes png = test::encode_png(4, 2, pattern());
  png.resize(png.size() / 2);
  std::string e = error_of(write("cut.gltf", textured_doc(json::array({data_image(png)}), {{"source", 0}})));
  EXPECT_HAS(e, "images[0]");
  EXPECT_HAS(e, "PNG");
  Bytes jpeg = test::encode_jpeg(16, 16, std::vector<uint8_t>(16 * 16 * 4, 90));
  for (size_t i = jpeg.size() / 3; i < jpeg.size() - 2; ++i) jpeg[i] = uint8_t(i * 7);  // scrambled entropy data
  e = error_of(write("bad.gltf", textured_doc(json::array({data_image(jpeg, "image/jpeg")}), {{"source", 0}})));
  EXPECT_HAS(e, "JPEG");
  const Scene s = load_gltf(write("gif.gltf", textured_doc(json::array({data_image(Bytes{'G', 'I', 'F', '8', '9', 'a'}, "image/gif")}), {{"source", 0}})));
  EXPECT_TRUE(has_warning(s, {"textures[0]", "images[0] is GIF", "untextured"}));
}

TEST_F(LoaderRobustness, ImageBufferViewPastItsBufferIsRefusedBeforeAnyDecoder) {
  // The GLB heap over-read: an image bufferView longer than its buffer.
  const Bytes png = test::encode_png(4, 2, pattern());
  Bytes bin = triangle_bytes();
  bin.insert(bin.end(), png.begin(), png.end());
  while (bin.size() % 4) bin.push_back(0);
  json d = textured_doc({{{"bufferView", 3}, {"mimeType", "image/png"}}}, {{"source", 0}});
  d["buffers"][0].erase("uri");
  d["buffers"][0]["byteLength"] = bin.size();
  d["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 68}, {"byteLength", png.size() + 4096}});
  const std::string e = error_of(write_bytes("overread.glb", test::glb_bytes(d, bin)));
  EXPECT_HAS(e, "bufferViews[3]");
  EXPECT_HAS(e, "run past the end of buffers[0]");
  d["bufferViews"][3]["byteLength"] = png.size();  // the same file, in bounds: decodes
  EXPECT_EQ(load_gltf(write_bytes("inbounds.glb", test::glb_bytes(d, bin))).textures[0].rgba, pattern());
}

TEST_F(LoaderRobustness, WebpSourceFirstBasisuFallbackUsed) {
  std::vector<uint8_t> red(4 * 2 * 4, 0), blue(4 * 2 * 4, 0);
  for (size_t i = 0; i < 8; ++i) red[i * 4] = 255, red[i * 4 + 3] = 255, blue[i * 4 + 2] = 255, blue[i * 4 + 3] = 255;
  const json images = {data_image(test::encode_webp_lossless(4, 2, red), "image/webp"), data_image(test::encode_png(4, 2, blue)),
                       data_image(Bytes{0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n'}, "image/ktx2")};
  Scene s = load_gltf(write("webp.gltf", textured_doc(images, {{"source", 1}, {"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}})));
  EXPECT_EQ(s.textures[0].rgba, red);
  s = load_gltf(write("basisu.gltf", textured_doc(images, {{"source", 1}, {"extensions", {{"KHR_texture_basisu", {{"source", 2}}}}}})));
  EXPECT_EQ(s.textures[0].rgba, blue);
  s = load_gltf(write("ktx.gltf", textured_doc(images, {{"extensions", {{"KHR_texture_basisu", {{"source", 2}}}}}})));
  EXPECT_TRUE(has_warning(s, {"textures[0]", "KTX2", "untextured"}));
}

// ----------------------------------------------------------- compressed geometry

// The scene's triangles as sorted lists of corner positions (encoders reorder vertices).
std::vector<std::vector<float>> triangles_of(const Scene& s) {
  std::vector<std::vector<float>> out;
  for (const Primitive& p : s.primitives)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      std::vector<std::vector<float>> corners;
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 v = p.positions[p.indices[t + k]];
        corners.push_back({v.x, v.y, v.z});
      }
      std::sort(corners.begin(), corners.end());
      std::vector<float> flat;
      for (auto& c : corners) flat.insert(flat.end(), c.begin(), c.end());
      out.push_back(flat);
    }
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<glm::vec3> kQuad = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {1, 0.5f, 1}};
const std::vector<uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3, 0, 1, 4};

Scene plain_quad() {
  test::TestMesh m;
  m.positions = kQuad;
  m.indices = kQuadIndices;
  test::GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  return load_gltf(w.write(test::make_temp_dir("plainquad") + "/q.gltf"));
}

TEST_F(LoaderRobustness, DracoPrimitivesDecode) {
  const Bytes draco = test::encode_draco(kQuad, kQuadIndices);
  json d = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_draco_mesh_compression"}},
            {"extensionsRequired", {"KHR_draco_mesh_compression"}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1},
                                         {"extensions", {{"KHR_draco_mesh_compression",
                                                          {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}}}}}}}},
            {"accessors", {{{"componentType", 5126}, {"count", kQuad.size()}, {"type", "VEC3"}},
                           {{"componentType", 5125}, {"count", kQuadIndices.size()}, {"type", "SCALAR"}}}},
            {"bufferViews", {{{"buffer", 0}, {"byteLength", draco.size()}}}},
            {"buffers", {{{"byteLength", draco.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(draco)}}}}};
  const Scene s = load_gltf(write("draco.gltf", d));
  EXPECT_EQ(triangles_of(s), triangles_of(plain_quad()));
  // A count the data does not have: refused by name, nothing read past the decoded arrays.
  d["accessors"][0]["count"] = 4;
  const std::string e = error_of(write("count.gltf", d));
  EXPECT_HAS(e, "accessors[0]");
  EXPECT_HAS(e, "Draco");
  // Corrupt compressed bytes: one clean error.
  Bytes bad = draco;
  for (size_t i = 8; i < bad.size(); ++i) bad[i] ^= 0x5A;
  d["accessors"][0]["count"] = kQuad.size();
  d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + test::base64(bad);
  error_of(write("corrupt.gltf", d));
}

TEST_F(LoaderRobustness, MeshoptBufferViewsDecode) {
  const Bytes v = test::encode_meshopt_vertices(kQuad.data(), kQuad.size(), 12);
  const Bytes i = test::encode_meshopt_triangles(kQuadIndices, kQuad.size());
  Bytes packed = v;
  while (packed.size() % 4) packed.push_back(0);
  const size_t index_offset = packed.size();
  packed.insert(packed.end(), i.begin(), i.end());
  auto ext = [](size_t offset, size_t length, size_t stride, size_t count, const char* mode) {
    return json{{"EXT_meshopt_compression", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length},
                                             {"byteStride", stride}, {"count", count}, {"mode", mode}}}};
  };
  const size_t vbytes = kQuad.size() * 12, ibytes = kQuadIndices.size() * 4;
  json d = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"extensionsRequired", {"EXT_meshopt_compression"}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", kQuad.size()}, {"type", "VEC3"}},
                           {{"bufferView", 1}, {"componentType", 5125}, {"count", kQuadIndices.size()}, {"type", "SCALAR"}}}},
            {"bufferViews", {{{"buffer", 1}, {"byteLength", vbytes}, {"byteStride", 12},
                              {"extensions", ext(0, v.size(), 12, kQuad.size(), "ATTRIBUTES")}},
                             {{"buffer", 1}, {"byteOffset", vbytes}, {"byteLength", ibytes},
                              {"extensions", ext(index_offset, i.size(), 4, kQuadIndices.size(), "TRIANGLES")}}}},
            {"buffers", {{{"byteLength", packed.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(packed)}},
                         {{"byteLength", vbytes + ibytes}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}}};
  const Scene s = load_gltf(write("meshopt.gltf", d));
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(s.primitives[0].positions, kQuad);  // meshopt keeps the vertex order: exact
  EXPECT_EQ(triangles_of(s), triangles_of(plain_quad()));  // the index codec may rotate a triangle's corners
  EXPECT_FALSE(has_warning(s, {"buffers[1]"})) << "a meshopt fallback buffer is expected to have no data";
  d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = 1000;  // past the view's byteLength
  EXPECT_HAS(error_of(write("count.gltf", d)), "does not fit the bufferView's byteLength");
}

TEST_F(LoaderRobustness, DracoAssetFromAssetsNextLoads) {
  const auto next = test::assets_next_dir();
  if (!next) GTEST_SKIP() << "../shared/assets-next not found (set VKPHONG_ASSETS_NEXT)";
  const std::string path = *next + "/2CylinderEngine-Draco/2CylinderEngine.gltf";
  // Expected triangles from the JSON alone (index counts over the node instances),
  // independent of the decoder, which must produce exactly that many.
  json d;
  std::ifstream(path) >> d;
  std::function<size_t(int)> count = [&](int n) {
    const json& node = d["nodes"][size_t(n)];
    size_t t = 0;
    if (node.contains("mesh"))
      for (const json& p : d["meshes"][node["mesh"].get<size_t>()]["primitives"])
        t += d["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>() / 3;
    if (node.contains("children"))
      for (const json& c : node["children"]) t += count(c.get<int>());
    return t;
  };
  size_t expected = 0;
  for (const json& n : d["scenes"][d.value("scene", 0)]["nodes"]) expected += count(n.get<int>());
  const Scene s = load_gltf(path);
  EXPECT_EQ(s.triangle_count(), expected);
  EXPECT_GT(expected, 100000u);
}

// ------------------------------------------------------ messages in the user's words

TEST_F(LoaderRobustness, Gltf1IsRefusedNamingTheVersionAndAConverter) {
  json d = {{"asset", {{"version", "1.0"}}}, {"meshes", {{"m", {{"primitives", json::array()}}}}}};
  const std::string e = error_of(write("old.gltf", d));
  EXPECT_HAS(e, "glTF \"1.0\"");
  EXPECT_HAS(e, "gltf-pipeline");
  d.erase("asset");
  EXPECT_HAS(error_of(write("older.gltf", d)), "glTF 1.0");
}

TEST_F(LoaderRobustness, NonGltfFilesSaySoWithoutRawBytes) {
  const Bytes png = test::encode_png(4, 2, pattern());
  for (const char* name : {"image.gltf", "image.glb", "data.bin"}) {
    const std::string e = error_of(write_bytes(name, png));
    EXPECT_HAS(e, "not a glTF file (JSON or GLB)");
  }
  // JSON that breaks: where, not the bytes.
  const std::string e = error_of(write_bytes("broken.gltf", Bytes{'{', '"', 'a', '"', ':', 0xFF, 0xFE}));
  EXPECT_HAS(e, "not valid JSON");
}

TEST_F(LoaderRobustness, SparseNonGlbIsRefusedFromItsFirstBytes) {
  const std::string p = file("huge.glb");
  std::ofstream(p).put('\0');
  fs::resize_file(p, uint64_t(1) << 30);  // sparse: no disk used
  EXPECT_HAS(error_of(p), "not a glTF file (JSON or GLB)");
}

TEST_F(LoaderRobustness, ExternalBufferIsReadOnlyUpToByteLength) {
  write_bytes("big.bin", triangle_bytes());
  fs::resize_file(file("big.bin"), uint64_t(2) << 30);  // 2 GiB, sparse; byteLength says 68
  json d = triangle_doc();
  d["buffers"][0]["uri"] = "big.bin";
  EXPECT_EQ(load_gltf(write("big.gltf", d)).triangle_count(), 1u);
}

TEST_F(LoaderRobustness, MissingAndUnreadableBuffersSayWhy) {
  json d = triangle_doc();
  d["buffers"][0]["uri"] = "sponza.bin";
  std::string e = error_of(write("missing.gltf", d));
  for (const char* part : {"buffers[0]", "\"sponza.bin\"", "no such file", "the scene's folder"}) EXPECT_HAS(e, part);
  ASSERT_EQ(mkfifo(file("fifo.bin").c_str(), 0600), 0);
  d["buffers"][0]["uri"] = "fifo.bin";
  e = error_of(write("fifo.gltf", d));
  EXPECT_HAS(e, "buffers[0]");
  EXPECT_HAS(e, "FIFO");
  fs::create_directory(file("dir.bin"));
  d["buffers"][0]["uri"] = "dir.bin";
  EXPECT_HAS(error_of(write("dir.gltf", d)), "a directory");
}

TEST_F(LoaderRobustness, LongPathToAnExistingSceneSaysTooLong) {
  const std::string scene = write("t.gltf", triangle_doc());
  std::string p = dir_;
  while (p.size() < 4200) p += "/.";
  const std::string e = error_of(p + "/t.gltf");
  EXPECT_HAS(e, "longer than the system accepts");
  EXPECT_EQ(load_gltf(scene).triangle_count(), 1u);
}

TEST_F(LoaderRobustness, SchemaTypeErrorsNameTheMemberAndTheType) {
  struct Case {
    std::function<void(json&)> edit;
    std::vector<std::string> parts;
  };
  const Case cases[] = {
      {[](json& d) { d["meshes"][0]["primitives"] = d["meshes"][0]["primitives"][0]; },
       {"meshes[0].primitives", "expected an array of objects", "found an object"}},
      {[](json& d) { d["nodes"][0]["mesh"] = "0"; }, {"nodes[0].mesh", "non-negative integer", "found a string"}},
      {[](json& d) { d["accessors"][0]["count"] = 1.5; }, {"accessors[0].count", "found a fractional number"}},
      {[](json& d) { d["meshes"] = json::object(); }, {"meshes", "expected an array of objects"}},
      {[](json& d) { d["bufferViews"][0]["byteStride"] = 256; }, {"bufferViews[0].byteStride", "4 to 252"}},
      {[](json& d) { d["nodes"][0]["mesh"] = 7; }, {"nodes[0].mesh", "meshes[7] does not exist"}},
  };
  int k = 0;
  for (const Case& c : cases) {
    json d = triangle_doc();
    c.edit(d);
    const std::string e = error_of(write("schema" + std::to_string(k++) + ".gltf", d));
    for (const std::string& part : c.parts) EXPECT_HAS(e, part);
  }
  // Allowed: byteStride 252 (the maximum) and integers written as 4.0.
  json d = triangle_doc();
  d["accessors"][1]["count"] = 3.0;
  EXPECT_EQ(load_gltf(write("float.gltf", d)).triangle_count(), 1u);
}

}  // namespace
}  // namespace vkphong
