// Base colour textures and alpha modes on the device, against closed forms:
// a square filling an orthographic view, textured with a tiny PNG written by
// the test (a data: URI), lit head-on by one directional light so that each
// pixel is kd x the texel's linear colour (pbr: the derived mapping's kd and
// constant rough highlight).
// Tolerances are stated per test (measured values in the commit message).
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "device_fixture.h"
#include "frame/render_target.h"
#include "gltf_writer.h"
#include "png_data.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "scene/pbr_mapping.h"
#include "shading/attachments.h"
#include "textured_quads.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

constexpr int kTex = 4;  // the texture is kTex x kTex
// The test texture: distinct colours, texel (1, 1) mid-grey sRGB 188, alpha
// 64 or 192 in a checker (below and above a 0.5 cutoff).
std::vector<unsigned char> test_texels() {
  std::vector<unsigned char> t;
  for (int j = 0; j < kTex; ++j)
    for (int i = 0; i < kTex; ++i) {
      if (i == 1 && j == 1) t.insert(t.end(), {188, 188, 188});
      else t.insert(t.end(), {static_cast<unsigned char>(30 + 70 * i), static_cast<unsigned char>(30 + 70 * j),
                               static_cast<unsigned char>(230 - 40 * i - 20 * j)});
      t.push_back((i + j) % 2 ? 64 : 192);
    }
  return t;
}

using Quad = TexturedQuad;

std::string write_scene(const std::string& path, const std::vector<Quad>& quads, const json& sampler,
                        const std::vector<unsigned char>& texels = test_texels()) {
  return write_textured_quads(path, quads, sampler, {kTex, kTex, texels});
}

const json kNearestRepeat = {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 10497}, {"wrapT", 10497}};

json lambert_colour(glm::dvec3 kd, const std::string& alpha_mode = "OPAQUE", double transparency = 1.0) {
  return {{"extensions", {{"KHR_materials_common",
                           {{"technique", "LAMBERT"},
                            {"values", {{"diffuse", {kd.x, kd.y, kd.z, 1.0}}, {"transparency", transparency}}}}}}},
          {"alphaMode", alpha_mode}};
}

// The texel a REPEAT/NEAREST lookup at uv reads, or -1 when uv is within
// `margin` texels of a texel edge (ambiguous under rounding).
int repeat_texel(glm::dvec2 uv, double margin = 0.1) {
  int out[2];
  for (int c = 0; c < 2; ++c) {
    const double t = (uv[c] - std::floor(uv[c])) * kTex;
    const double frac = t - std::floor(t);
    if (frac < margin || frac > 1.0 - margin) return -1;
    out[c] = int(std::floor(t)) % kTex;
  }
  return out[1] * kTex + out[0];
}

glm::dvec3 texel_linear(int index) {
  const auto t = test_texels();
  return {srgb_to_linear(t[size_t(index) * 4]), srgb_to_linear(t[size_t(index) * 4 + 1]),
          srgb_to_linear(t[size_t(index) * 4 + 2])};
}

class TextureAlphaTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("texture");
  }
  Image render_file(const std::string& path, ShadingModel model = ShadingModel::Phong, Scene* loaded = nullptr) {
    Scene scene = load_gltf(path);
    RenderSettings s;
    s.width = s.height = kSize;
    s.shading = model;
    Image img = render(scene, s).image;
    if (loaded) *loaded = std::move(scene);
    return img;
  }
  // The uv that the quad (uv0 top-left, uv1 bottom-right) has at pixel (x, y)'s centre.
  static glm::dvec2 uv_at(int x, int y, glm::dvec2 uv0 = {0, 0}, glm::dvec2 uv1 = {1, 1}) {
    return uv0 + (uv1 - uv0) * glm::dvec2((x + 0.5) / kSize, (y + 0.5) / kSize);
  }
  static glm::dvec3 rgb(const Image& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
  }
  static constexpr int kSize = 96;
  std::string dir_;
};

// A roughness-1 dielectric of base colour c lit head on by Il = 1 (the
// derived mapping, scene/pbr_mapping.h): kd = 0.96 c and the n = 0 highlight
// ks = 0.04 x pbr_lobe_scale(1), constant.
glm::dvec3 rough_dielectric(const glm::dvec3& c) { return 0.96 * c + glm::dvec3(0.04 * pbr_lobe_scale(1.0)); }

// pbr baseColorTexture x baseColorFactor (c), NEAREST: at texel centres the
// pixel is rough_dielectric(c x linear(texel)). Tolerance 3e-3 absolute: lavapipe's sRGB decode and filtering differ from the exact sRGB curve by up to 2.1e-3 (measured).
TEST_F(TextureAlphaTest, PixelIsKdTimesTheTexelsLinearColourAtTexelCentres) {
  const glm::dvec3 kd(0.8, 0.6, 0.4);
  json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {kd.x, kd.y, kd.z, 1.0}}, {"metallicFactor", 0.0},
                                      {"roughnessFactor", 1.0}, {"baseColorTexture", {{"index", 0}}}}}};
  for (ShadingModel model : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Hybrid, ShadingModel::FastPhong}) {
    Image img = render_file(write_scene(dir_ + "/pbr.gltf", {{0.0, {0, 0}, {1, 1}, m}}, kNearestRepeat), model);
    double worst = 0.0;
    for (int j = 0; j < kTex; ++j)
      for (int i = 0; i < kTex; ++i) {
        const int x = (2 * i + 1) * kSize / (2 * kTex), y = (2 * j + 1) * kSize / (2 * kTex);
        const glm::dvec3 want = rough_dielectric(kd * texel_linear(j * kTex + i));
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(rgb(img, x, y)[c] - want[c]));
        EXPECT_EQ(img.at(x, y, 3), 1.0f);
      }
    std::printf("%s: kd x texel, max abs error %.3g\n", to_string(model), worst);
    EXPECT_LT(worst, 3e-3) << to_string(model);
  }
}

// sRGB 188 decodes to 0.5029 (the image is VK_FORMAT_R8G8B8A8_SRGB): not 188/255 = 0.737.
TEST_F(TextureAlphaTest, SrgbTexelsAreDecodedToLinear) {
  Image img = render_file(write_scene(dir_ + "/grey.gltf", {{0.0, {0, 0}, {1, 1}, lambert_textured()}}, kNearestRepeat));
  const int x = 3 * kSize / (2 * kTex), y = 3 * kSize / (2 * kTex);  // texel (1, 1)
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(x, y, c), srgb_to_linear(188), 3e-3);
  EXPECT_NEAR(srgb_to_linear(188), 0.5029, 1e-4);
}

// The flat model reads one texel per triangle, at the mean of its vertices' uv.
TEST_F(TextureAlphaTest, FlatShadingUsesTheCentroidsTexel) {
  Image img = render_file(write_scene(dir_ + "/flat.gltf", {{0.0, {0, 0}, {1, 1}, lambert_textured()}}, kNearestRepeat),
                          ShadingModel::Flat);
  // Triangle (0, 3, 2): top-left, bottom-left, bottom-right; its centroid uv (1/3, 2/3) is texel (1, 2).
  const glm::dvec3 want = texel_linear(2 * kTex + 1);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(4, kSize - 4, c), want[c], 3e-3);
}

// Coordinates outside [0, 1]: REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT.
TEST_F(TextureAlphaTest, WrapModes) {
  const glm::dvec2 uv0(-1.0, -1.0), uv1(2.0, 2.0);
  struct Mode { int gl; const char* name; };
  for (Mode mode : {Mode{10497, "REPEAT"}, Mode{33071, "CLAMP_TO_EDGE"}, Mode{33648, "MIRRORED_REPEAT"}}) {
    json sampler = {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", mode.gl}, {"wrapT", mode.gl}};
    Image img = render_file(write_scene(dir_ + "/wrap.gltf", {{0.0, uv0, uv1, lambert_textured()}}, sampler));
    int checked = 0;
    for (int y = 0; y < kSize; y += 3)
      for (int x = 0; x < kSize; x += 3) {
        glm::dvec2 uv = uv_at(x, y, uv0, uv1);
        int t[2];
        bool ok = true;
        for (int c = 0; c < 2; ++c) {
          double u = uv[c];
          if (mode.gl == 33071) u = std::clamp(u, 0.0, 1.0 - 1e-9);
          if (mode.gl == 33648) {
            const double m = u - 2.0 * std::floor(u / 2.0);  // [0, 2)
            u = m < 1.0 ? m : 2.0 - m;
          }
          const double f = (u - std::floor(u)) * kTex;
          if (mode.gl != 33071 && (f - std::floor(f) < 0.1 || f - std::floor(f) > 0.9)) ok = false;
          if (mode.gl == 33071 && uv[c] > 0.0 && uv[c] < 1.0 && (f - std::floor(f) < 0.1 || f - std::floor(f) > 0.9))
            ok = false;
          t[c] = std::min(int(std::floor(f)), kTex - 1);
        }
        if (!ok) continue;
        const glm::dvec3 want = texel_linear(t[1] * kTex + t[0]);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(img.at(x, y, c), want[c], 3e-3) << mode.name << " at " << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 300) << mode.name;
  }
}

// KHR_texture_transform: uv' = T R S uv, R turning the image counter-clockwise
// in glTF's v-down uv (u' = c u + s v, v' = -s u + c v): every pixel shows the
// texel its transformed uv lands in (REPEAT), anisotropic scales included.
TEST_F(TextureAlphaTest, TextureTransformMovesTexels) {
  struct Case { glm::dvec2 offset, scale; double rotation; };
  for (const Case& k : {Case{{0.5, 0.0}, {1, 1}, 0.0}, Case{{0, 0}, {2, 0.5}, 0.0}, Case{{0.25, -0.5}, {1.5, 1}, 1.5707963267948966},
                        Case{{0.1, 0.2}, {1, 1}, 0.6}}) {
    json m = lambert_textured();
    json tt = {{"offset", {k.offset.x, k.offset.y}}, {"scale", {k.scale.x, k.scale.y}}, {"rotation", k.rotation}};
    // The transform sits on a pbr textureInfo (a rough dielectric: rough_dielectric()).
    m = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0},
                                   {"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", tt}}}}}}}};
    Image img = render_file(write_scene(dir_ + "/transform.gltf", {{0.0, {0, 0}, {1, 1}, m}}, kNearestRepeat));
    const double c = std::cos(k.rotation), s = std::sin(k.rotation);
    int checked = 0;
    for (int y = 0; y < kSize; y += 2)
      for (int x = 0; x < kSize; x += 2) {
        const glm::dvec2 uv = uv_at(x, y);
        const glm::dvec2 su = uv * k.scale;
        const glm::dvec2 t = glm::dvec2(c * su.x + s * su.y, -s * su.x + c * su.y) + k.offset;
        const int texel = repeat_texel(t);
        if (texel < 0) continue;
        const glm::dvec3 want = rough_dielectric(texel_linear(texel));
        for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(img.at(x, y, ch), want[ch], 3e-3) << x << "," << y << " rotation " << k.rotation;
        ++checked;
      }
    EXPECT_GT(checked, 500);
  }
}

// The extension's worked example: offset [0, 1], rotation pi/2, scale 0.5
// "uses the lower left quadrant": only texels with i < 2 (left) and j >= 2
// (bottom rows) show, and all four of them do.
TEST_F(TextureAlphaTest, TextureTransformWorkedExampleShowsTheLowerLeftQuadrant) {
  json tt = {{"offset", {0.0, 1.0}}, {"rotation", 1.5707963267948966}, {"scale", {0.5, 0.5}}};
  json m = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0},
                                      {"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", tt}}}}}}}};
  Image img = render_file(write_scene(dir_ + "/worked.gltf", {{0.0, {0, 0}, {1, 1}, m}}, kNearestRepeat));
  std::set<int> seen;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const glm::dvec3 px = rgb(img, x, y);
      int best = -1;
      double best_d = 1e9;
      for (int t = 0; t < kTex * kTex; ++t) {
        const double d = glm::length(px - rough_dielectric(texel_linear(t)));
        if (d < best_d) best_d = d, best = t;
      }
      ASSERT_LT(best_d, 5e-3) << "pixel " << x << "," << y << " is no texel";
      seen.insert(best);
    }
  EXPECT_EQ(seen, (std::set<int>{2 * kTex + 0, 2 * kTex + 1, 3 * kTex + 0, 3 * kTex + 1}));
}

// MASK: alpha = texel.a (64 or 192 of 255) against the cutoff 0.5: the low
// texels are discarded (A = 0, RGB 0), the rest drawn opaque (A = 1).
TEST_F(TextureAlphaTest, MaskDiscardsBelowTheCutoff) {
  json m = lambert_textured("MASK");
  for (ShadingModel model : kAllShadingModels) {
    Image img = render_file(write_scene(dir_ + "/mask.gltf", {{0.0, {0, 0}, {1, 1}, m}}, kNearestRepeat), model);
    for (int j = 0; j < kTex; ++j)
      for (int i = 0; i < kTex; ++i) {
        const int x = (2 * i + 1) * kSize / (2 * kTex), y = (2 * j + 1) * kSize / (2 * kTex);
        if (model == ShadingModel::Flat) continue;  // one texel per triangle: checked below
        const bool low = (i + j) % 2 == 1;
        EXPECT_EQ(img.at(x, y, 3), low ? 0.0f : 1.0f) << to_string(model) << " texel " << i << "," << j;
        if (low) {
          EXPECT_EQ(img.at(x, y, 0), 0.0f);
        }
      }
    if (model == ShadingModel::Flat) {
      // Centroid uv (1/3, 2/3): texel (1, 2), alpha 64: the whole lower-left triangle is discarded.
      EXPECT_EQ(img.at(4, kSize - 4, 3), 0.0f);
      // Triangle (0, 2, 1): centroid (2/3, 1/3), texel (2, 1), alpha 64 too.
      EXPECT_EQ(img.at(kSize - 4, 4, 3), 0.0f);
    }
  }
  // The default cutoff is 0.5; 0.2 keeps every texel.
  m["alphaCutoff"] = 0.2;
  Image img = render_file(write_scene(dir_ + "/mask2.gltf", {{0.0, {0, 0}, {1, 1}, m}}, kNearestRepeat));
  for (int y = 2; y < kSize; y += 7)
    for (int x = 2; x < kSize; x += 7) EXPECT_EQ(img.at(x, y, 3), 1.0f);
}

// OPAQUE ignores alpha: A = 1 even where the texel's alpha is 64.
TEST_F(TextureAlphaTest, OpaqueIgnoresAlpha) {
  Image img = render_file(write_scene(dir_ + "/opaque.gltf", {{0.0, {0, 0}, {1, 1}, lambert_textured("OPAQUE", 0.3)}},
                                      kNearestRepeat));
  for (int y = 2; y < kSize; y += 7)
    for (int x = 2; x < kSize; x += 7) EXPECT_EQ(img.at(x, y, 3), 1.0f);
}

// BLEND: a half-transparent square over an opaque one is the "over"
// composite of the two colours; A = a + 1 x (1 - a) = 1. Two blended squares
// are composited back to front whichever comes first in the file.
TEST_F(TextureAlphaTest, BlendIsOverCompositedBackToFront) {
  const glm::dvec3 back(0.9, 0.1, 0.2), mid(0.1, 0.8, 0.3), front(0.2, 0.3, 0.9);
  const double a_mid = 0.5, a_front = 0.3;
  {
    Image img = render_file(write_scene(dir_ + "/blend1.gltf",
                                        {{0.5, {0, 0}, {1, 1}, lambert_colour(mid, "BLEND", a_mid)},
                                         {0.0, {0, 0}, {1, 1}, lambert_colour(back)}},
                                        kNearestRepeat));
    const glm::dvec3 want = a_mid * mid + (1 - a_mid) * back;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(kSize / 2, kSize / 2, c), want[c], 1e-5);
    EXPECT_NEAR(img.at(kSize / 2, kSize / 2, 3), 1.0, 1e-6);
  }
  const glm::dvec3 want = a_front * front + (1 - a_front) * (a_mid * mid + (1 - a_mid) * back);
  // File order front, mid, opaque back; and the reverse.
  std::vector<Quad> quads = {{1.0, {0, 0}, {1, 1}, lambert_colour(front, "BLEND", a_front)},
                             {0.5, {0, 0}, {1, 1}, lambert_colour(mid, "BLEND", a_mid)},
                             {0.0, {0, 0}, {1, 1}, lambert_colour(back)}};
  for (int order = 0; order < 2; ++order) {
    if (order == 1) std::reverse(quads.begin(), quads.end());
    for (ShadingModel model : kAllShadingModels) {
      Image img = render_file(write_scene(dir_ + "/blend2.gltf", quads, kNearestRepeat), model);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(img.at(kSize / 3, kSize / 2, c), want[c], 1e-5) << to_string(model) << " order " << order;
      EXPECT_NEAR(img.at(kSize / 3, kSize / 2, 3), 1.0, 1e-6);
    }
  }
  // Over nothing: A is the coverage-like a, RGB a x colour.
  Image img = render_file(write_scene(dir_ + "/blend3.gltf", {{0.5, {0, 0}, {1, 1}, lambert_colour(mid, "BLEND", a_mid)}},
                                      kNearestRepeat));
  EXPECT_NEAR(img.at(kSize / 2, kSize / 2, 3), a_mid, 1e-6);
  EXPECT_NEAR(img.at(kSize / 2, kSize / 2, 1), a_mid * mid.y, 1e-5);
}

// LINEAR_MIPMAP_LINEAR on a square minified 2x (each pixel covers 2x2
// texels: 16 pixels across uv 0..8 of the 4-texel texture, REPEAT) reads mip
// level 1: the mean of the 2x2 block, averaged in linear space
// (frame/mip_chain.h), at every pixel, the diagonal between the two
// triangles included. Tolerance 1e-2: the level is rounded to 8-bit sRGB again.
TEST_F(TextureAlphaTest, MipmapsAverageMinifiedTexels) {
  const json sampler = {{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}};
  constexpr int kPixels = 16;
  Scene scene = load_gltf(write_scene(dir_ + "/mip.gltf", {{0.0, {0, 0}, {kPixels / 2.0, kPixels / 2.0}, lambert_textured()}},
                                      sampler));
  RenderSettings s;
  s.width = s.height = kPixels;
  s.shading = ShadingModel::Phong;
  Image img = render(scene, s).image;
  double worst = 0.0;
  int checked = 0;
  for (int y = 0; y < kPixels; ++y)
    for (int x = 0; x < kPixels; ++x) {
      glm::dvec3 mean(0.0);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) mean += texel_linear((2 * (y % 2) + j) * kTex + 2 * (x % 2) + i) / 4.0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.at(x, y, c) - mean[c]));
      ++checked;
    }
  std::printf("mip level 1 vs the mean of 2x2 linear texels: max abs error %.3g over %d pixels\n", worst, checked);
  EXPECT_LT(worst, 1e-2);
}

// BLEND with --aov: the term layers blend like the beauty, so they still sum
// to it; normal and depth are the opaque square's.
TEST_F(TextureAlphaTest, BlendedAovLayersSumToTheBeautyAndKeepTheOpaqueDepth) {
  Scene scene = load_gltf(write_scene(dir_ + "/aov.gltf",
                                      {{0.5, {0, 0}, {1, 1}, lambert_colour({0.1, 0.8, 0.3}, "BLEND", 0.4)},
                                       {0.0, {0, 0}, {1, 1}, lambert_textured()}},
                                      kNearestRepeat));
  RenderSettings s;
  s.width = s.height = kSize;
  s.aov = true;
  for (ShadingModel model : kAllShadingModels) {
    s.shading = model;
    Image img = render(scene, s).image;
    const int depth = img.channel_index("depth.Z");
    for (int y = 5; y < kSize; y += 11)
      for (int x = 5; x < kSize; x += 11) {
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (const char* layer : {"emission", "ambient", "diffuse", "specular", "transmitted"})
            sum += img.at(x, y, img.channel_index(std::string(layer) + "." + "RGB"[c]));
          EXPECT_NEAR(sum, img.at(x, y, c), 1e-5) << to_string(model);
        }
        EXPECT_NEAR(img.at(x, y, depth), 3.0, 1e-4) << to_string(model);  // the opaque square at z = 0
      }
  }
}

// Without AOVs the beauty is drawn into single-channel planes, with them into
// one RGBA attachment (shading/attachments.h); the two must hold the same
// pixels. A frame with a BLEND draw has an A plane, which blends 1 x src alpha
// where the RGBA attachment's alpha blends with (1, 1 - src alpha); an opaque
// frame of one sample has none: its alpha is coverage, read from the R plane's
// sign bit (MASK's discarded texels and a black square's +0 red included).
// Also resolved from 4 samples (always an A plane) and in RGBA16F. Against the
// AOV builds of the shaders, whose arithmetic differs by an instruction or
// two: within 1e-6 absolute on values <= 1 (measured: at most 1.2e-7, one or
// two fp32 ulps; RGBA16F identical).
// The G, B pair (twice a plane's bytes) only up to 1 GiB: an RGBA32F frame of
// 16384x16384 (the pair 2 GiB, lavapipe's largest allocation) keeps the planes,
// whose 1 GiB check_frame_memory() allows; RGBA16F's pair of that size is 1 GiB.
TEST(CoveragePair, FitsUpToOneGibibyte) {
  EXPECT_TRUE(coverage_pair_fits(uint64_t(11585) * 11585, 4));
  EXPECT_FALSE(coverage_pair_fits(uint64_t(11586) * 11586, 4));
  EXPECT_FALSE(coverage_pair_fits(uint64_t(16384) * 16384, 4));
  EXPECT_TRUE(coverage_pair_fits(uint64_t(16384) * 16384, 2));
}

TEST_F(TextureAlphaTest, PlanarBeautyHoldsTheRgbaBeautysPixels) {
  // BLEND: the square reaches beyond the opaque one: alpha 0.4 there, 1 over it, 0 outside.
  Scene blend = load_gltf(write_scene(dir_ + "/planar-blend.gltf",
                                      {{0.5, {0, 0}, {1, 1}, lambert_colour({0.1, 0.8, 0.3}, "BLEND", 0.4), 0.8},
                                       {0.0, {0, 0}, {1, 1}, lambert_textured(), 0.6}},
                                      kNearestRepeat));
  // Opaque: a black square (red +0, alpha 1) before a MASK square (alpha 0 where it discards).
  Scene opaque = load_gltf(write_scene(dir_ + "/planar-opaque.gltf",
                                       {{0.5, {0, 0}, {1, 1}, lambert_colour({0.0, 0.0, 0.0}), 0.25},
                                        {0.0, {0, 0}, {1, 1}, lambert_textured("MASK"), 0.6}},
                                       kNearestRepeat));
  struct Case {
    const char* name;
    const Scene* scene;
    ColorFormat format;
    int samples;
    bool whole;  // the whole image cleared per frame (a fill of its memory), not the render area (the render pass)
  };
  constexpr ColorFormat f32 = ColorFormat::Rgba32f, f16 = ColorFormat::Rgba16f;
  for (const Case& k : {Case{"BLEND", &blend, f32, 1, false}, Case{"BLEND", &blend, f32, 4, false},
                        Case{"opaque", &opaque, f32, 1, false}, Case{"opaque", &opaque, f32, 1, true},
                        Case{"opaque", &opaque, f32, 4, false}, Case{"opaque", &opaque, f16, 1, false},
                        Case{"opaque", &opaque, f16, 1, true}}) {
    if (k.samples > 1 && !(supported_sample_counts(*ctx_, k.format) & VK_SAMPLE_COUNT_4_BIT)) continue;
    RenderSettings s;
    s.width = s.height = kSize;
    s.samples = k.samples;
    s.color_format = k.format;
    s.bounded_render_area = !k.whole;
    for (ShadingModel model : kAllShadingModels) {
      if (k.samples > 1 && shading_model_info(model).stage == LightingStage::Deferred) continue;  // refused with MSAA
      if (k.format != ColorFormat::Rgba32f && shading_model_info(model).stage == LightingStage::Deferred) continue;
      const std::string what = std::string(k.name) + ", " + to_string(model) + ", " + to_string(k.format) + ", " +
                               std::to_string(k.samples) + " sample(s)" + (k.whole ? ", whole image" : "");
      s.shading = model;
      s.aov = false;
      const Image planar = render(*k.scene, s).image;
      s.aov = true;
      const Image rgba = render(*k.scene, s).image;
      ASSERT_EQ(planar.channels, (std::vector<std::string>{"R", "G", "B", "A"})) << what;
      double worst = 0.0;
      size_t partial = 0, uncovered = 0, black = 0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(planar.at(x, y, c)) - rgba.at(x, y, c)));
          const float a = planar.at(x, y, 3);
          partial += a > 0.0f && a < 1.0f;
          uncovered += a == 0.0f;
          black += a == 1.0f && planar.at(x, y, 0) == 0.0f;
        }
      std::printf("%s: planar vs RGBA beauty, max abs difference %.3g\n", what.c_str(), worst);
      EXPECT_LE(worst, 1e-6) << what;
      EXPECT_GT(uncovered, 0u) << what;
      if (k.scene == &blend) {
        EXPECT_GT(partial, 0u) << what << ": no alpha between 0 and 1 to compare";
      }
      if (k.scene == &opaque && k.samples == 1) {
        EXPECT_GT(black, 0u) << what << ": no drawn black pixel";
      }
    }
  }
}

TEST_F(TextureAlphaTest, RequirementsReportTexturesAndAlphaModes) {
  Scene scene = load_gltf(write_scene(dir_ + "/req.gltf",
                                      {{0.5, {0, 0}, {1, 1}, lambert_colour({1, 1, 1}, "BLEND", 0.5)},
                                       {0.0, {0, 0}, {1, 1}, lambert_textured("MASK")}},
                                      kNearestRepeat));
  SceneRequirements r = analyse(scene, RenderSettings{});
  EXPECT_EQ(r.textures, 1u);
  EXPECT_TRUE(r.alpha_mask);
  EXPECT_TRUE(r.alpha_blend);
  EXPECT_FALSE(r.alpha_opaque);
  EXPECT_TRUE(r.specialization().uses(MapSlot::Base));
  EXPECT_TRUE(r.specialization().alpha_modes);
  EXPECT_NE(describe(r).find("textures 1, alpha modes MASK, BLEND"), std::string::npos) << describe(r);
  // Two pipelines: the blended one differs in its key.
  ASSERT_EQ(r.pipeline_variants().size(), 2u);
  EXPECT_NE(r.pipeline_variants()[0].key(), r.pipeline_variants()[1].key());
  // Untextured opaque scene: neither constant is on.
  Scene plain = load_gltf(write_scene(dir_ + "/plain.gltf", {{0.0, {0, 0}, {1, 1}, lambert_colour({1, 1, 1})}},
                                      kNearestRepeat));
  SceneRequirements p = analyse(plain, RenderSettings{});
  EXPECT_FALSE(p.specialization().uses(MapSlot::Base));
  EXPECT_FALSE(p.specialization().alpha_modes);
}

TEST_F(TextureAlphaTest, MissingOrUndecodableImageIsOneErrorNamingIt) {
  std::string path = write_scene(dir_ + "/bad.gltf", {{0.0, {0, 0}, {1, 1}, lambert_textured()}}, kNearestRepeat);
  std::ifstream in(path);
  json doc = json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  in.close();
  // A PNG signature, then garbage: a corrupt PNG (bytes of no known format only warn: docs/robustness.md).
  doc["images"][0]["uri"] = "data:image/png;base64," + base64({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3, 4});
  write_json(doc, path);
  try {
    load_gltf(path);
    FAIL() << "loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("images[0]: the PNG data cannot be decoded"), std::string::npos) << e.what();
  }
  doc["images"][0]["uri"] = "missing.png";
  write_json(doc, path);
  try {
    load_gltf(path);
    FAIL() << "loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("images[0].uri \"missing.png\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

// The Khronos textured assets, lit for the test (they have no lights): the
// textured faces are not one uniform colour.
TEST_F(TextureAlphaTest, KhronosTexturedAssetsShowTheirTexture) {
  const std::string root = assets_dir().value_or("");
  int rendered = 0;
  for (const char* file : {"khronos/BoxTextured/BoxTextured.gltf", "khronos/BoxTextured/BoxTextured-MaterialsCommon.gltf",
                           "khronos/TextureCoordinateTest/TextureCoordinateTest.gltf"}) {
    const std::string path = root + "/" + file;
    if (root.empty() || !std::ifstream(path)) continue;
    Scene scene = load_gltf(path);
    ASSERT_FALSE(scene.textures.empty()) << file;
    scene.ambient = glm::dvec3(0.5);
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(-0.3, -0.5, -1.0));
    scene.lights.push_back(sun);
    RenderSettings s;
    s.width = s.height = 128;
    Image img = render(scene, s).image;
    double lo = 1e9, hi = -1e9;
    int covered = 0;
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x)
        if (img.at(x, y, 3) == 1.0f) {
          ++covered;
          const double l = img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2);
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
    std::printf("%s: %d covered pixels, R+G+B from %.3f to %.3f\n", file, covered, lo, hi);
    EXPECT_GT(covered, 500) << file;
    EXPECT_GT(hi - lo, 0.2) << file << ": the texture is not visible";
    ++rendered;
  }
  if (!rendered) GTEST_SKIP() << "Khronos assets not found (VKPHONG_ASSETS or /work/shared/assets)";
}

}  // namespace
}  // namespace vkphong::test
