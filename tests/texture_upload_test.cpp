// How textures reach the device (frame/gpu_textures.h, frame/texel_uses.h):
// written in place into linear images or through staging buffers, in RGBA8
// or narrowed to R8 (occlusion) and R8G8 (metallic-roughness's G and B), the
// image is the same, bit for bit: every variant is rendered and compared
// with RGBA8 through staging (the upload vkphong has always made). The
// textures have odd sizes (rows whose pitch a linear image pads) and the
// quad minifies them between levels 1 and 2 with LINEAR_MIPMAP_LINEAR, so
// the chain and the base level are both sampled. Also: take_textures frees
// the texels, and a GltfSource's later poses (no texels) draw the kept upload.
// Textures left encoded (LoadOptions::decode_at_upload, what `render` loads)
// are decoded by the upload, into the image's memory where they can be: the
// same image by every path, and a corrupt one is an Error naming it.
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "device_fixture.h"
#include "frame/gpu_textures.h"
#include "frame/texel_uses.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "textured_quads.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

constexpr int kSize = 48;

TestTexture noise_texture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  TestTexture t{w, h, {}};
  for (int i = 0; i < w * h * 4; ++i) t.rgba.push_back(static_cast<unsigned char>(rng() & 0xff));
  return t;
}

// One quad lit head-on, its metallic-roughness material reading a base
// colour (texture 0, sRGB), a metallic-roughness map (1) and an occlusion
// map (2), each its own odd-sized image; texture 3 is read by no material.
std::string write_mapped_quad(const std::string& name) {
  TexturedQuad q;
  q.uv0 = {0.0, 0.0};
  q.uv1 = {5.0, 3.0};  // 37 x 5 texels over 48 pixels: a level of detail near 1.5 (more for the others)
  q.material = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 1}}}}},
                {"occlusionTexture", {{"index", 2}, {"strength", 1.0}}}};
  const json sampler = {{"magFilter", 9729}, {"minFilter", 9987}};
  const std::string path = write_textured_quads(name, {q}, sampler, noise_texture(37, 23, 1));
  json doc = json::parse(std::ifstream(path));
  const TestTexture more[] = {noise_texture(29, 31, 2), noise_texture(41, 17, 3), noise_texture(8, 8, 4)};
  for (const TestTexture& t : more) {
    doc["images"].push_back({{"uri", "data:image/png;base64," + base64(png_rgba(t.width, t.height, t.rgba))}});
    doc["textures"].push_back({{"source", int(doc["images"].size()) - 1}, {"sampler", 0}});
  }
  doc["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = 3.0;
  doc["extras"]["ambient"] = {0.3, 0.3, 0.3};  // the occlusion map shows on the ambient
  return write_json(doc, name);
}

// One quad whose base colour (texture 0) and emissive map (texture 1) read the
// same image with the same sampler, as CesiumMilkTruck's two textures do, and
// whose occlusion map (texture 2) reads it through another sampler (nearest).
std::string write_repeated_texture_quad(const std::string& name) {
  TexturedQuad q;
  q.uv0 = {0.0, 0.0};
  q.uv1 = {5.0, 3.0};  // minified between levels: the chain is sampled
  q.material = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                {"emissiveTexture", {{"index", 1}}},
                {"emissiveFactor", {0.25, 0.5, 0.75}},
                {"occlusionTexture", {{"index", 2}, {"strength", 1.0}}}};
  const json sampler = {{"magFilter", 9729}, {"minFilter", 9987}};
  const std::string path = write_textured_quads(name, {q}, sampler, noise_texture(37, 23, 5));
  json doc = json::parse(std::ifstream(path));
  doc["textures"].push_back({{"source", 0}, {"sampler", 0}});
  doc["samplers"].push_back({{"magFilter", 9728}, {"minFilter", 9984}});
  doc["textures"].push_back({{"source", 0}, {"sampler", int(doc["samplers"].size()) - 1}});
  doc["extras"]["ambient"] = {0.3, 0.3, 0.3};  // the occlusion map shows on the ambient
  return write_json(doc, name);
}

class TextureUploadTest : public DeviceTest {
 protected:
  Image render_with(const Scene& scene, std::shared_ptr<const GpuTextures> textures) {
    renderer_->keep_textures(std::move(textures), scene.textures_id);
    return render(scene, settings()).image;
  }
  static RenderSettings settings() {
    RenderSettings s;
    s.width = s.height = kSize;
    return s;
  }
};

void expect_same_pixels(const Image& a, const Image& b, const char* what) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
  size_t differing = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differing += std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(float)) != 0;
  EXPECT_EQ(differing, 0u) << what;
}

TEST_F(TextureUploadTest, EveryUploadPathAndFormatRendersTheSameImage) {
  GltfSource source(write_mapped_quad("texture_upload.gltf"));
  Scene scene = source.scene_at({}, 0.0);
  resolve_lighting(scene, settings(), nullptr);
  const std::vector<TexelUse> uses = texel_uses(scene);
  ASSERT_EQ(uses.size(), 4u);
  EXPECT_EQ(uses[0], TexelUse::All);
  EXPECT_EQ(uses[1], TexelUse::GreenBlue);
  EXPECT_EQ(uses[2], TexelUse::Red);
  EXPECT_EQ(uses[3], TexelUse::None);

  const Image reference = render_with(scene, std::make_shared<const GpuTextures>(*ctx_, scene.textures, std::vector<TexelUse>{}, false));
  double lit = 0.0;
  for (float v : reference.pixels) lit += v;
  ASSERT_GT(lit, 0.0) << "the quad must show its maps";

  const auto narrow_staged = std::make_shared<const GpuTextures>(*ctx_, scene.textures, uses, false);
  EXPECT_EQ(narrow_staged->format(1), VK_FORMAT_R8G8_UNORM);
  EXPECT_EQ(narrow_staged->format(2), VK_FORMAT_R8_UNORM);
  EXPECT_EQ(narrow_staged->format(3), VK_FORMAT_UNDEFINED);
  EXPECT_FALSE(narrow_staged->written_in_place(0));
  expect_same_pixels(reference, render_with(scene, narrow_staged), "R8 / R8G8 through staging");

  const auto rgba_in_place = std::make_shared<const GpuTextures>(*ctx_, scene.textures);
  expect_same_pixels(reference, render_with(scene, rgba_in_place), "RGBA8 in place");
  const auto narrow_in_place = std::make_shared<const GpuTextures>(*ctx_, scene.textures, uses);
  expect_same_pixels(reference, render_with(scene, narrow_in_place), "R8 / R8G8 in place");
  if (ctx_->device_name().find("llvmpipe") != std::string::npos) {
    for (size_t i = 0; i < 3; ++i) EXPECT_TRUE(narrow_in_place->written_in_place(i)) << i << ": lavapipe samples linear images";
  }
}

TEST_F(TextureUploadTest, TakenTexelsAreFreedAndLaterPosesDrawTheKeptUpload) {
  const std::string path = write_mapped_quad("texture_take.gltf");
  const Scene copy = [&] {
    Scene s = GltfSource(path).scene_at({}, 0.0);
    resolve_lighting(s, settings(), nullptr);
    return s;
  }();
  const Image expected = render(copy, settings()).image;  // uploaded by the frame itself, texels kept

  GltfSource source(path);
  Scene first = source.take_scene_at({}, 0.0);
  resolve_lighting(first, settings(), nullptr);
  ASSERT_FALSE(first.textures[0].rgba.empty());
  renderer_->take_textures(first);
  for (const Texture& t : first.textures) EXPECT_TRUE(t.rgba.empty()) << t.name << ": freed once uploaded";
  expect_same_pixels(expected, render(first, settings()).image, "the taken upload");

  Scene later = source.scene_at({}, 0.0);  // after take_scene_at: the textures without texels
  resolve_lighting(later, settings(), nullptr);
  ASSERT_EQ(later.textures.size(), first.textures.size());
  EXPECT_EQ(later.textures_id, first.textures_id);
  for (size_t i = 0; i < later.textures.size(); ++i) {
    EXPECT_TRUE(later.textures[i].rgba.empty());
    EXPECT_EQ(later.textures[i].width, copy.textures[i].width);
    EXPECT_EQ(later.textures[i].srgb, copy.textures[i].srgb);
  }
  expect_same_pixels(expected, render(later, settings()).image, "a later pose");
}

TEST_F(TextureUploadTest, ARepeatedTextureIsHeldAndUploadedOnceAndDrawsTheSameImage) {
  GltfSource source(write_repeated_texture_quad("texture_repeated.gltf"));
  Scene scene = source.scene_at({}, 0.0);
  resolve_lighting(scene, settings(), nullptr);
  ASSERT_EQ(scene.textures.size(), 3u);
  EXPECT_EQ(scene.textures[1].same_as, 0) << "the same image and sampler as texture 0";
  EXPECT_TRUE(scene.textures[1].rgba.empty()) << "no copy of the texels";
  EXPECT_EQ(scene.textures[2].same_as, -1) << "another sampler: a texture of its own";
  EXPECT_FALSE(scene.textures[2].rgba.empty());
  const Material& m = scene.materials.at(0);
  EXPECT_EQ(m.maps[int(MapSlot::Emissive)].texture, 0);
  EXPECT_EQ(m.maps[int(MapSlot::Occlusion)].texture, 2);
  const std::vector<TexelUse> uses = texel_uses(scene);
  EXPECT_EQ(uses.at(1), TexelUse::None);
  const auto once = std::make_shared<const GpuTextures>(*ctx_, scene.textures, uses);
  EXPECT_EQ(once->format(1), VK_FORMAT_UNDEFINED) << "not uploaded";
  const Image merged = render_with(scene, once);

  // The file as before textures were merged: texture 1 with its own texels, read by the emissive map.
  Scene separate = scene;
  separate.textures[1].rgba = separate.textures[0].rgba;
  separate.textures[1].same_as = -1;
  separate.materials[0].maps[int(MapSlot::Emissive)].texture = 1;
  const auto twice = std::make_shared<const GpuTextures>(*ctx_, separate.textures, texel_uses(separate));
  EXPECT_EQ(twice->format(1), VK_FORMAT_R8G8B8A8_SRGB);
  const Image reference = render_with(separate, twice);
  double emitted = 0.0;
  for (float v : reference.pixels) emitted += v;
  ASSERT_GT(emitted, 0.0) << "the quad must show its maps";
  expect_same_pixels(reference, merged, "one upload for the repeated texture");
}

TEST_F(TextureUploadTest, TexturesDecodedByTheUploadRenderTheSameImageByEveryPath) {
  const std::string path = write_mapped_quad("texture_decode_at_upload.gltf");
  Scene decoded = GltfSource(path).scene_at({}, 0.0);
  resolve_lighting(decoded, settings(), nullptr);
  const Image reference =
      render_with(decoded, std::make_shared<const GpuTextures>(*ctx_, decoded.textures, std::vector<TexelUse>{}, false));

  LoadOptions at_upload;
  at_upload.decode_at_upload = true;
  Scene encoded = GltfSource(path, at_upload).scene_at({}, 0.0);
  resolve_lighting(encoded, settings(), nullptr);
  ASSERT_EQ(encoded.textures.size(), decoded.textures.size());
  for (size_t i = 0; i < encoded.textures.size(); ++i) {
    EXPECT_TRUE(encoded.textures[i].rgba.empty()) << i << ": no texels decoded at load";
    ASSERT_TRUE(encoded.textures[i].encoded) << i;
    EXPECT_EQ(encoded.textures[i].width, decoded.textures[i].width) << i << ": the size from the header";
    EXPECT_EQ(encoded.textures[i].height, decoded.textures[i].height) << i;
  }
  const std::vector<TexelUse> uses = texel_uses(encoded);
  expect_same_pixels(reference, render_with(encoded, std::make_shared<const GpuTextures>(*ctx_, encoded.textures)),
                     "decoded into RGBA8 in place");
  expect_same_pixels(reference, render_with(encoded, std::make_shared<const GpuTextures>(*ctx_, encoded.textures, uses)),
                     "decoded, narrowed in place");
  expect_same_pixels(reference,
                     render_with(encoded, std::make_shared<const GpuTextures>(*ctx_, encoded.textures, uses, false)),
                     "decoded, through staging");
  GltfSource fresh(path, at_upload);  // what `render` does: a new textures_id, its texels taken
  Scene taken = fresh.take_scene_at({}, 0.0);
  resolve_lighting(taken, settings(), nullptr);
  ASSERT_TRUE(taken.textures[0].encoded);
  renderer_->take_textures(taken);
  for (const Texture& t : taken.textures) EXPECT_FALSE(t.encoded) << t.name << ": the bytes freed once uploaded";
  expect_same_pixels(reference, render(taken, settings()).image, "decoded by take_textures");
}

TEST_F(TextureUploadTest, AnImageThatFailsToDecodeAtUploadIsAnErrorNamingIt) {
  LoadOptions at_upload;
  at_upload.decode_at_upload = true;
  Scene scene = GltfSource(write_mapped_quad("texture_corrupt_at_upload.gltf"), at_upload).scene_at({}, 0.0);
  ASSERT_TRUE(scene.textures.at(0).encoded);
  EncodedTexels cut = *scene.textures[0].encoded;
  cut.bytes.resize(cut.bytes.size() / 2);  // the header whole (the load read it), the data cut short
  scene.textures[0].encoded = std::make_shared<const EncodedTexels>(std::move(cut));  // RGBA8: in place, into the image
  for (bool in_place : {true, false}) {
    try {
      GpuTextures textures(*ctx_, scene.textures, texel_uses(scene), in_place);
      ADD_FAILURE() << "uploaded a cut PNG";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_NE(std::string(e.what()).find("texture_corrupt_at_upload.gltf: images[0]: the PNG data cannot be decoded"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace vkphong::test
