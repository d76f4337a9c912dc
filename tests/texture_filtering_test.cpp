// Texture filtering on the device against closed forms: the mip chain (made
// in linear space, every level, any size), the level of detail (right at
// triangle edges and under every shading model), each filter and wrap mode of
// the glTF sampler and its defaults. Scenes: textured squares seen head-on
// by an orthographic camera, LAMBERT kd = the texel, one light along the view
// (tests/textured_quads.h), so a pixel is the sampled texel's linear colour.
//
// Tolerances. A texel is stored as 8-bit sRGB, so a mip level's value is the
// exact linear mean rounded to the nearest sRGB code: expected values are
// rounded the same way (srgb_quantised). lavapipe's sRGB decode and filtering
// differ from the exact curve by up to 2.1e-3 (texture_alpha_test measured);
// kDecode = 3e-3 covers that. The failures these tests catch are 0.1 or more.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "scene/gltf_loader.h"
#include "textured_quads.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

constexpr double kDecode = 3e-3;
constexpr int kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985,
              kNearestMipmapLinear = 9986, kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497, kClampToEdge = 33071, kMirroredRepeat = 33648;
constexpr int kMipmapFilters[] = {kNearestMipmapNearest, kLinearMipmapNearest, kNearestMipmapLinear,
                                  kLinearMipmapLinear};

using Rgb = glm::ivec3;  // an 8-bit sRGB colour

// The linear value of the 8-bit sRGB code nearest to linear v (sRGB-space rounding).
double srgb_quantised(double v) {
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return srgb_to_linear(int(std::lround(std::clamp(s, 0.0, 1.0) * 255.0)));
}

glm::dvec3 linear(Rgb c) { return {srgb_to_linear(c.x), srgb_to_linear(c.y), srgb_to_linear(c.z)}; }

TestTexture texture_of(int w, int h, Rgb (*colour)(int i, int j)) {
  TestTexture t{w, h, {}};
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const Rgb c = colour(i, j);
      t.rgba.insert(t.rgba.end(), {static_cast<unsigned char>(c.x), static_cast<unsigned char>(c.y),
                                   static_cast<unsigned char>(c.z), 255});
    }
  return t;
}

constexpr Rgb kBlack{0, 0, 0}, kWhite{255, 255, 255};
// Two colours whose sRGB-space mean is far from their linear mean in every channel.
constexpr Rgb kCheckA{255, 40, 188}, kCheckB{0, 220, 60};

json sampler(int mag, int min, int wrap_s = kRepeat, int wrap_t = kRepeat) {
  return {{"magFilter", mag}, {"minFilter", min}, {"wrapS", wrap_s}, {"wrapT", wrap_t}};
}

class TextureFilteringTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("filtering");
  }
  Scene load(const std::vector<TexturedQuad>& quads, const json& s, const TestTexture& tex) {
    return load_gltf(write_textured_quads(dir_ + "/scene.gltf", quads, s, tex));
  }
  Image render_at(const Scene& scene, ShadingModel model, int size) {
    RenderSettings s;
    s.width = s.height = size;
    s.shading = model;
    return render(scene, s).image;
  }
  std::string dir_;
};

// The uv at pixel (x, y)'s centre of a quad spanning `half` of the [-1, 1]
// view (size pixels), uv0 at its top-left corner and uv1 at its bottom-right.
glm::dvec2 uv_at(int x, int y, int size, const TexturedQuad& q) {
  const glm::dvec2 p((x + 0.5) / size * 2.0 - 1.0, (y + 0.5) / size * 2.0 - 1.0);  // y down
  const glm::dvec2 t = (p + q.half) / (2.0 * q.half);
  return q.uv0 + (q.uv1 - q.uv0) * t;
}

// The texel index a wrap mode maps integer texel coordinate i to, in a row of n.
int wrap_index(int i, int n, int mode) {
  if (mode == kClampToEdge) return std::clamp(i, 0, n - 1);
  if (mode == kMirroredRepeat) {
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  return ((i % n) + n) % n;
}

// A magnified 1-texel black/white checkerboard with NEAREST magnification and
// any mipmapped minification filter: the level of detail is below 0 at every
// pixel, so every pixel is one of the two colours -- the one its uv lands in
// -- also in the 2x2 quads that the triangles' shared diagonal and the
// square's silhouette cross. Before the fix, those quads' level of detail
// came from garbage helper-pixel coordinates (texturing.glsl): lines of the
// grey 1x1 level along every edge, in every shading model (issue 12).
TEST_F(TextureFilteringTest, MagnifiedCheckerboardShowsOnlyItsTwoColoursAlongEdgesToo) {
  constexpr int kTexels = 8, kSize = 96;
  const TestTexture tex = texture_of(kTexels, kTexels, [](int i, int j) { return (i + j) % 2 ? kWhite : kBlack; });
  const TexturedQuad quad{0.0, {0, 0}, {1, 1}, lambert_textured(), 0.8};  // 9.6 pixels per texel
  for (int min_filter : kMipmapFilters) {
    const Scene scene = load({quad}, sampler(kNearest, min_filter), tex);
    for (ShadingModel model : kAllShadingModels) {
      // One mipmapped filter under every model; the others under Phong.
      if (min_filter != kNearestMipmapNearest && model != ShadingModel::Phong) continue;
      const Image img = render_at(scene, model, kSize);
      int covered = 0, foreign = 0, misplaced = 0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          if (img.at(x, y, 3) != 1.0f) continue;
          ++covered;
          const double v = img.at(x, y, 0);
          bool two = std::abs(v) < 1e-4 || std::abs(v - 1.0) < 1e-4;
          for (int c = 1; c < 3; ++c) two = two && std::abs(img.at(x, y, c) - v) < 1e-4;
          if (!two) {
            if (foreign++ == 0) ADD_FAILURE() << "first foreign colour " << v << " at " << x << "," << y;
            continue;
          }
          // Which one: the texel its uv lands in (flat: the centroid's, checked by texture_alpha_test).
          const glm::dvec2 t = uv_at(x, y, kSize, quad) * double(kTexels);
          const glm::dvec2 f = t - glm::floor(t);
          if (model == ShadingModel::Flat || f.x < 0.1 || f.x > 0.9 || f.y < 0.1 || f.y > 0.9) continue;
          const double want = (int(t.x) + int(t.y)) % 2 ? 1.0 : 0.0;
          if (std::abs(v - want) > 1e-4) ++misplaced;
        }
      std::printf("%s, minFilter %d: %d covered pixels, %d not black or white, %d the wrong texel\n",
                  to_string(model), min_filter, covered, foreign, misplaced);
      EXPECT_GT(covered, 0.6 * 0.8 * 0.8 * kSize * kSize);
      EXPECT_EQ(foreign, 0) << to_string(model) << ", minFilter " << min_filter;
      EXPECT_EQ(misplaced, 0) << to_string(model) << ", minFilter " << min_filter;
    }
  }
}

// A 1-texel checkerboard of kCheckA and kCheckB minified ~5x (256 texels on
// 48 pixels): every mip level from 1 on is uniformly the mean of the two
// colours in linear space (each level-1 texel averages two of each), so every
// pixel is that mean -- also at the edges (a level of detail collapsed to the
// base level there would show a pure colour: magnification is NEAREST), and
// not the sRGB-space mean (channel 0: 0.5 against 0.21), for each mipmapped
// minFilter and every shading model but flat (one base-level texel per
// triangle by definition: docs/scene-format.md).
TEST_F(TextureFilteringTest, MinifiedCheckerboardIsTheLinearMeanOfItsColours) {
  constexpr int kTexels = 256, kSize = 64;
  const TestTexture tex = texture_of(kTexels, kTexels, [](int i, int j) { return (i + j) % 2 ? kCheckA : kCheckB; });
  const glm::dvec3 mean = (linear(kCheckA) + linear(kCheckB)) / 2.0;
  const glm::dvec3 want(srgb_quantised(mean.x), srgb_quantised(mean.y), srgb_quantised(mean.z));
  for (int min_filter : kMipmapFilters) {
    const Scene scene = load({{0.0, {0, 0}, {1, 1}, lambert_textured(), 0.75}}, sampler(kNearest, min_filter), tex);
    for (ShadingModel model : kAllShadingModels) {
      if (model == ShadingModel::Flat) continue;
      if (min_filter != kLinearMipmapLinear && model != ShadingModel::Phong) continue;
      const Image img = render_at(scene, model, kSize);
      int covered = 0;
      double worst = 0.0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          if (img.at(x, y, 3) != 1.0f) continue;
          ++covered;
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.at(x, y, c) - want[c]));
        }
      std::printf("%s, minFilter %d: %d covered pixels, max |pixel - linear mean| %.3g\n", to_string(model),
                  min_filter, covered, worst);
      EXPECT_GT(covered, 0.9 * 0.75 * 0.75 * kSize * kSize);
      EXPECT_LT(worst, kDecode) << to_string(model) << ", minFilter " << min_filter;
    }
  }
}

// A 5x3 texture (odd, not a power of two) minified beyond its last level: the
// chain 5x3 -> 2x1 -> 1x1 must end in the mean of all 15 texels. A box filter
// with the exact coverage weights does (5 -> 2: weights 1, 1, 1/2 and 1/2, 1,
// 1); a bilinear 2:1 blit reads only texels 0, 1, 3 and 4 of each row and
// drops column 2 entirely -- here the only bright one.
TEST_F(TextureFilteringTest, OddSizedMipChainEndsInTheMeanOfEveryTexel) {
  const TestTexture tex = texture_of(5, 3, [](int i, int j) { return i == 2 ? kWhite : Rgb{20 + 30 * j, 10 * i, 60}; });
  glm::dvec3 mean(0.0);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) mean += linear(i == 2 ? kWhite : Rgb{20 + 30 * j, 10 * i, 60}) / 15.0;
  const glm::dvec3 want(srgb_quantised(mean.x), srgb_quantised(mean.y), srgb_quantised(mean.z));
  constexpr int kSize = 32;
  // uv 0..64 on 32 pixels: 10 texels per pixel across, a level of detail above 3 (clamped to level 2, 1x1).
  const TexturedQuad quad{0.0, {0, 0}, {64, 64}, lambert_textured()};
  for (int min_filter : {kNearestMipmapNearest, kLinearMipmapLinear}) {
    const Scene scene = load({quad}, sampler(kLinear, min_filter), tex);
    for (ShadingModel model : {ShadingModel::Phong, ShadingModel::FastPhong}) {
      const Image img = render_at(scene, model, kSize);
      double worst = 0.0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.at(x, y, c) - want[c]));
      std::printf("%s, minFilter %d: max |pixel - mean of the 15 texels| %.3g\n", to_string(model), min_filter, worst);
      EXPECT_LT(worst, kDecode) << to_string(model) << ", minFilter " << min_filter;
    }
  }
}

// LINEAR magnification interpolates the decoded (linear) texel values between
// texel centres: a 2x1 black/white texture across the square has the value
// s = 2u - 1/2 between the centres (u = 1/4 and 3/4), and beyond them what the
// wrap mode puts next to the edge texel (CLAMP_TO_EDGE: the texel itself;
// REPEAT: the other end). Interpolating the sRGB codes instead would give
// 0.21 at s = 1/2. NEAREST magnification: the texel u lands in. Tolerance:
// kDecode + 1/256 (lavapipe's 8-bit filter weights).
TEST_F(TextureFilteringTest, MagnificationFiltersAndWrapModesOfTheEdgeTexels) {
  constexpr int kSize = 64;
  const TestTexture tex = texture_of(2, 1, [](int i, int) { return i ? kWhite : kBlack; });
  for (int mag : {kNearest, kLinear})
    for (int wrap : {kClampToEdge, kRepeat, kMirroredRepeat}) {
      const Scene scene = load({{0.0, {0, 0}, {1, 1}, lambert_textured()}}, sampler(mag, kLinearMipmapLinear, wrap, wrap), tex);
      const Image img = render_at(scene, ShadingModel::Phong, kSize);
      double worst = 0.0;
      for (int x = 0; x < kSize; ++x) {
        const double s = (x + 0.5) / kSize * 2.0 - 0.5;  // in texel units, texel i's centre at s = i
        double want;
        if (mag == kNearest) {
          want = s + 0.5 < 1.0 ? 0.0 : 1.0;
        } else {
          const int i = int(std::floor(s));
          const double f = s - i;
          want = (1.0 - f) * wrap_index(i, 2, wrap) + f * wrap_index(i + 1, 2, wrap);  // texel i's value is i
        }
        for (int y = 0; y < kSize; y += 9) worst = std::max(worst, std::abs(img.at(x, y, 0) - want));
      }
      std::printf("magFilter %d, wrap %d: max |pixel - closed form| %.3g\n", mag, wrap, worst);
      EXPECT_LT(worst, kDecode + 1.0 / 256.0) << "magFilter " << mag << ", wrap " << wrap;
    }
}

// Every pair of wrap modes (wrapS, wrapT) on uv -1..2, magnified 8x with
// NEAREST: each pixel is the texel the modes map its texel coordinates to,
// with a mipmapped and a non-mipmapped minification filter.
TEST_F(TextureFilteringTest, WrapModesPerAxis) {
  constexpr int kTexels = 4, kSize = 96;
  auto colour = [](int i, int j) { return Rgb{40 + 60 * i, 40 + 60 * j, 100}; };
  const TestTexture tex = texture_of(kTexels, kTexels, colour);
  const TexturedQuad quad{0.0, {-1, -1}, {2, 2}, lambert_textured()};
  const int modes[] = {kRepeat, kClampToEdge, kMirroredRepeat};
  int k = 0;
  for (int ws : modes)
    for (int wt : modes) {
      const int min_filter = k++ % 2 ? kNearest : kLinearMipmapLinear;
      const Image img = render_at(load({quad}, sampler(kNearest, min_filter, ws, wt), tex), ShadingModel::Phong, kSize);
      int checked = 0;
      double worst = 0.0;
      for (int y = 1; y < kSize; y += 3)
        for (int x = 1; x < kSize; x += 3) {
          const glm::dvec2 t = uv_at(x, y, kSize, quad) * double(kTexels);
          const glm::dvec2 f = t - glm::floor(t);
          if (f.x < 0.1 || f.x > 0.9 || f.y < 0.1 || f.y > 0.9) continue;  // a texel edge: either side
          const glm::dvec3 want = linear(colour(wrap_index(int(std::floor(t.x)), kTexels, ws),
                                                wrap_index(int(std::floor(t.y)), kTexels, wt)));
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.at(x, y, c) - want[c]));
          ++checked;
        }
      EXPECT_GT(checked, 400);
      EXPECT_LT(worst, kDecode) << "wrapS " << ws << ", wrapT " << wt << ", minFilter " << min_filter;
    }
}

// glTF leaves filters undefined without a sampler or without the fields
// (implementation choice): LINEAR magnification, LINEAR_MIPMAP_LINEAR
// minification, REPEAT, as glTF viewers do (docs/scene-format.md). Rendered:
// the minified checkerboard is its linear mean (mipmaps in use).
TEST_F(TextureFilteringTest, MissingSamplerOrFieldsDefaultToLinearMipmapLinearRepeat) {
  const TestTexture tex = texture_of(256, 256, [](int i, int j) { return (i + j) % 2 ? kCheckA : kCheckB; });
  const glm::dvec3 mean = (linear(kCheckA) + linear(kCheckB)) / 2.0;
  for (const json& s : {json(nullptr), json::object(), json{{"wrapT", kClampToEdge}}}) {
    const Scene scene = load({{0.0, {0, 0}, {1, 1}, lambert_textured(), 0.75}}, s, tex);
    ASSERT_EQ(scene.textures.size(), 1u);
    const Texture& t = scene.textures[0];
    EXPECT_EQ(t.mag_filter, kLinear) << s.dump();
    EXPECT_EQ(t.min_filter, kLinearMipmapLinear) << s.dump();
    EXPECT_EQ(t.wrap_s, kRepeat) << s.dump();
    EXPECT_EQ(t.wrap_t, s.contains("wrapT") ? kClampToEdge : kRepeat) << s.dump();
    const Image img = render_at(scene, ShadingModel::Phong, 64);
    EXPECT_NEAR(img.at(32, 32, 0), srgb_quantised(mean.x), kDecode) << s.dump();
    EXPECT_NEAR(img.at(20, 41, 1), srgb_quantised(mean.y), kDecode) << s.dump();
  }
}

}  // namespace
}  // namespace vkphong::test
