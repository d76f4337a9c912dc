// The render target's knobs (RenderSettings::color_format, ::samples) against
// the default RGBA32F, one-sample render of the same plane scene:
//
// - RGBA16F: every channel within one half-float ULP of the RGBA32F value
//   (2^-10 relative: half has an 11-bit significand, so rounding to nearest is
//   within 2^-11 and truncation within 2^-10; plus 2^-24, the subnormal spacing,
//   for values near 0). Radiance at or above 65504 is an error, never an image.
// - MSAA 4: A is the covered fraction of 4 samples (0, 1/4, ... 1), fractional
//   only next to the silhouette; where all 4 samples are covered the pixel
//   equals the 1-sample render within 2e-3 relative (see the test for why).
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "frame/render_target.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

PlaneSetup lit_plane(double intensity) {
  PlaneSetup s;
  s.width = 96;
  s.height = 72;
  s.camera_distance = 3.2;  // the square inside the image: it has a silhouette
  s.material = common_material("PHONG", {0.1f, 0.1f, 0.1f}, {0.5f, 0.4f, 0.3f}, {0.6f, 0.6f, 0.6f}, 20.0);
  s.ambient = {0.2, 0.2, 0.2};
  s.lights.push_back({{{"type", "point"}, {"intensity", intensity}}, {{"translation", {0.3, 0.2, 1.0}}}});
  return s;
}

class RenderTargetTest : public DeviceTest {
 protected:
  RenderResult render_plane(const Scene& scene, const PlaneSetup& s, ColorFormat format, int samples) {
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.shading = ShadingModel::Phong;
    settings.aov = true;
    settings.color_format = format;
    settings.samples = samples;
    return render(scene, settings);
  }
};

TEST_F(RenderTargetTest, Rgba16fIsWithinOneHalfUlpOfRgba32f) {
  const PlaneSetup s = lit_plane(2.0);
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("rgba16f") + "/plane.gltf"));
  const Image full = render_plane(scene, s, ColorFormat::Rgba32f, 1).image;
  const Image half = render_plane(scene, s, ColorFormat::Rgba16f, 1).image;
  ASSERT_EQ(full.channels, half.channels);
  ASSERT_EQ(full.pixels.size(), half.pixels.size());
  double worst_ulps = 0.0;
  size_t differ = 0;
  for (size_t i = 0; i < full.pixels.size(); ++i) {
    const double f = full.pixels[i], h = half.pixels[i];
    const double ulp = std::ldexp(std::abs(f), -10) + std::ldexp(1.0, -24);
    worst_ulps = std::max(worst_ulps, std::abs(h - f) / ulp);
    differ += h != f;
  }
  EXPECT_LE(worst_ulps, 1.0);
  // The half image really is half: rounding shows somewhere.
  EXPECT_GT(differ, full.pixels.size() / 10);
}

TEST_F(RenderTargetTest, Rgba16fOverflowIsAnErrorNotAnInfImage) {
  // 1e6 at ~1 from the square: diffuse radiance ~2e5, above half's 65504
  // (lavapipe stores such a value as 65504, not Inf: it must still be refused).
  const PlaneSetup s = lit_plane(1e6);
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("rgba16f-hdr") + "/plane.gltf"));
  const Image full = render_plane(scene, s, ColorFormat::Rgba32f, 1).image;
  float brightest = 0.0f;
  for (float v : full.pixels) brightest = std::max(brightest, v);
  ASSERT_GT(brightest, kHalfFloatMax);  // the scene does exceed the range
  try {
    render_plane(scene, s, ColorFormat::Rgba16f, 1);
    FAIL() << "an RGBA16F render above 65504 returned an image";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rgba16f"), std::string::npos) << e.what();
  }
}

TEST_F(RenderTargetTest, Msaa4CoverageIsFractionalOnlyAtTheSilhouette) {
  if (!(supported_sample_counts(*ctx_, ColorFormat::Rgba32f) & VK_SAMPLE_COUNT_4_BIT))
    GTEST_SKIP() << ctx_->device_name() << " has no 4-sample rendering";
  const PlaneSetup s = lit_plane(2.0);
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("msaa") + "/plane.gltf"));
  const Image one = render_plane(scene, s, ColorFormat::Rgba32f, 1).image;
  const Image four = render_plane(scene, s, ColorFormat::Rgba32f, 4).image;
  ASSERT_EQ(one.channels, four.channels);
  const size_t nc = one.channels.size();
  auto a = [&](const Image& img, int x, int y) { return img.at(x, y, 3); };
  size_t fractional = 0, interior = 0;
  double worst_rel = 0.0, sum_one = 0.0, sum_four = 0.0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float a1 = a(one, x, y), a4 = a(four, x, y);
      sum_one += a1;
      sum_four += a4;
      EXPECT_TRUE(a1 == 0.0f || a1 == 1.0f) << x << "," << y << ": " << a1;
      // The mean of 4 samples of 0 or 1.
      EXPECT_EQ(a4 * 4.0f, std::round(a4 * 4.0f)) << x << "," << y << ": " << a4;
      if (a4 > 0.0f && a4 < 1.0f) {
        ++fractional;
        // Next to the 1-sample silhouette: a covered and an uncovered pixel within one pixel.
        bool covered = false, uncovered = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = std::clamp(x + dx, 0, s.width - 1), yy = std::clamp(y + dy, 0, s.height - 1);
            (a(one, xx, yy) > 0.5f ? covered : uncovered) = true;
          }
        EXPECT_TRUE(covered && uncovered) << "fractional coverage away from the silhouette at " << x << "," << y;
      } else if (a4 == 1.0f) {
        ++interior;
        // Fully covered: the same shading, except where two of the mesh's
        // triangles share the pixel; each is shaded at the pixel centre (no sample
        // shading), extrapolating its interpolated normal by under a pixel, and
        // the resolve averages them. On this plane that moves a normal component
        // or a radiance by up to ~1e-4 (measured 9e-5): relative to the value,
        // or to 0.1 below it (a normal component is of a unit vector; radiance
        // here is 0.1-1), 2e-3 holds that and still catches a wrong resolve (a
        // 1/4 blend with the background moves a value by 25%).
        for (size_t c = 0; c < nc; ++c) {
          const double v1 = one.pixels[(size_t(y) * s.width + x) * nc + c];
          const double v4 = four.pixels[(size_t(y) * s.width + x) * nc + c];
          worst_rel = std::max(worst_rel, std::abs(v4 - v1) / std::max(std::abs(v1), 0.1));
        }
      }
    }
  EXPECT_GT(fractional, size_t(s.width));  // the square's outline, at least one side's worth
  EXPECT_GT(interior, size_t(s.width * s.height / 4));
  EXPECT_LT(worst_rel, 2e-3);
  // Both estimate the square's area: they differ by at most about half the outline.
  EXPECT_NEAR(sum_four, sum_one, 0.5 * double(fractional) + 1.0);
}

TEST_F(RenderTargetTest, UnsupportedSampleCountsAreRefused) {
  const PlaneSetup s = lit_plane(2.0);
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("msaa-bad") + "/plane.gltf"));
  const VkSampleCountFlags counts = supported_sample_counts(*ctx_, ColorFormat::Rgba32f);
  int unsupported = 0;
  for (int n = 2; n <= 64 && !unsupported; n *= 2)
    if (!(counts & uint32_t(n))) unsupported = n;
  for (int n : {3, 0, unsupported}) {
    if (n == 0 && unsupported == 0) continue;
    try {
      render_plane(scene, s, ColorFormat::Rgba32f, n == 0 ? -1 : n);
      FAIL() << "--samples " << n << " rendered";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--samples"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vkphong::test
