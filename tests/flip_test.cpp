// FLIP (renderer/image/flip*.cpp) against closed forms and against means
// computed with the reference implementation (NVlabs/flip's C++ tool, built
// from its source outside this repository; only the numbers are stored here).
// Agreement asked for: 1 % relative on the mean; measured, it agrees to the
// six digits the tool prints, so the tolerance here is 0.2 % (float
// summation orders differ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

#include "image/exr.h"
#include "image/flip.h"
#include "image/flip_color.h"
#include "image/flip_compare.h"
#include "image/flip_heatmap.h"
#include "scene/image_decode.h"
#include "util/error.h"

namespace vkphong {
namespace {

constexpr double kAgreement = 2e-3;  // relative, see above

flip::RgbImage uniform(int w, int h, float r, float g, float b) {
  flip::RgbImage im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.rgb.insert(im.rgb.end(), {r, g, b});
  return im;
}

// The synthetic pairs (the reference tool was run on the same pixels, written
// as 8-bit PNGs and float EXRs).
unsigned char ldr_ref(int x, int y, int c) {
  const int v[3] = {(x * 4) & 255, (y * 5) & 255, ((x + y) * 3) & 255};
  return (unsigned char)v[c];
}
unsigned char ldr_test(int x, int y, int c) {
  if (x >= 20 && x < 36 && y >= 10 && y < 26) {
    const int square[3] = {200, 40, 40};
    return (unsigned char)square[c];
  }
  return (unsigned char)std::clamp(ldr_ref(x, y, c) + ((x * 7 + y * 13 + c) % 5) - 2, 0, 255);
}
float hdr_ref(int x, int y, int c) {
  if (x >= 40 && x < 44 && y >= 30 && y < 34) return 20.0f;
  const float v[3] = {0.01f + 4.0f * x / 63.0f, 0.02f + 2.0f * y / 47.0f, 0.5f * (x + y) / 110.0f};
  return v[c];
}
float hdr_test(int x, int y, int c) {  // the highlight a pixel to the right, the left half 10 % brighter
  if (x >= 41 && x < 45 && y >= 30 && y < 34) return 20.0f;
  const float v = hdr_ref(x, y, c) == 20.0f ? 0.5f : hdr_ref(x, y, c);
  return x < 32 ? v * 1.1f : v;
}

template <typename F>
flip::RgbImage generated(int w, int h, F value) {
  flip::RgbImage im{w, h, std::vector<float>(size_t(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) im.rgb[(size_t(y) * w + x) * 3 + c] = value(x, y, c);
  return im;
}

float srgb8(unsigned char v) { return flip::srgb_to_linear(float(v) / 255.0f); }

double mean_of(const std::vector<float>& e) { return flip::statistics(e).mean; }

TEST(Flip, DefaultPixelsPerDegreeIsThePapersSetup) {
  // 0.7 m from a 0.7 m wide 3840-pixel monitor: 3840 * pi / 180.
  EXPECT_NEAR(flip::kDefaultPpd, 67.0206, 1e-3);
  const flip::SpatialFilters s = flip::spatial_filters(flip::kDefaultPpd);
  const flip::FeatureFilters f = flip::feature_filters(flip::kDefaultPpd);
  EXPECT_EQ(s.radius, 10);  // ceil(3 sqrt(0.04 / (2 pi^2)) 67.02)
  EXPECT_EQ(f.radius, 9);   // ceil(3 * 0.5 * 0.082 * 67.02)
  double sy = 0, sg = 0, d1_pos = 0;
  for (float w : s.y) sy += w;
  for (float w : f.gauss) sg += w;
  for (float w : f.d1) d1_pos += std::max(0.0f, w);
  EXPECT_NEAR(sy, 1.0, 1e-5);
  EXPECT_NEAR(sg, 1.0, 1e-5);
  EXPECT_NEAR(d1_pos, 1.0, 1e-5);
}

TEST(Flip, IdenticalImagesHaveNoError) {
  const flip::RgbImage a = generated(40, 30, [](int x, int y, int c) { return srgb8(ldr_ref(x, y, c)); });
  for (float e : flip::ldr_flip(a, a)) ASSERT_EQ(e, 0.0f);
  const flip::RgbImage h = generated(40, 30, hdr_ref);
  for (float e : flip::hdr_flip(h, h, flip::hdr_exposures(h))) ASSERT_EQ(e, 0.0f);
}

// Uniform images have no features and filter to themselves: the error is the
// colour term alone. White is L* = 100, black 0 (a, b = 0): HyAB = 100, and
// the mapped error 0.95 + (100^0.7 - 0.4 cmax) / (0.6 cmax) * 0.05 with cmax the
// Hunt-adjusted HyAB^0.7 of green and blue, computed here in double from CIELAB.
TEST(Flip, BlackAgainstWhiteIsTheClosedForm) {
  const auto lab = [](double r, double g, double b) {
    const double X = 0.4123908 * r + 0.3575843 * g + 0.1804808 * b, Y = 0.2126390 * r + 0.7151687 * g + 0.0721923 * b,
                 Z = 0.0193308 * r + 0.1191948 * g + 0.9505322 * b;
    const auto f = [](double t) { return t > std::pow(6.0 / 29, 3) ? std::cbrt(t) : t / (3 * std::pow(6.0 / 29, 2)) + 4.0 / 29; };
    const double fx = f(X / 0.950428545), fy = f(Y), fz = f(Z / 1.088900371);
    const double L = 116 * fy - 16;
    return std::array<double, 3>{L, 0.01 * L * 500 * (fx - fy), 0.01 * L * 200 * (fy - fz)};
  };
  const auto g = lab(0, 1, 0), b = lab(0, 0, 1);
  const double cmax = std::pow(std::fabs(g[0] - b[0]) + std::hypot(g[1] - b[1], g[2] - b[2]), 0.7);
  const double expected = 0.95 + (std::pow(100.0, 0.7) - 0.4 * cmax) / (0.6 * cmax) * 0.05;
  const std::vector<float> e = flip::ldr_flip(uniform(24, 20, 0, 0, 0), uniform(24, 20, 1, 1, 1));
  for (float v : e) ASSERT_NEAR(v, expected, 1e-4);
  EXPECT_NEAR(expected, 0.9675, 5e-4);
}

TEST(Flip, SyntheticLdrPairAgreesWithTheReferenceImplementation) {
  const flip::RgbImage r = generated(64, 48, [](int x, int y, int c) { return srgb8(ldr_ref(x, y, c)); });
  const flip::RgbImage t = generated(64, 48, [](int x, int y, int c) { return srgb8(ldr_test(x, y, c)); });
  const std::vector<float> e = flip::ldr_flip(r, t);
  EXPECT_NEAR(mean_of(e), 0.086643, 0.086643 * kAgreement);
  EXPECT_NEAR(flip::statistics(e).max, 0.780214, 0.780214 * kAgreement);
}

TEST(Flip, SyntheticHdrPairAgreesWithTheReferenceImplementation) {
  const flip::RgbImage r = generated(64, 48, hdr_ref), t = generated(64, 48, hdr_test);
  const flip::Exposures x = flip::hdr_exposures(r);
  EXPECT_NEAR(x.start, -3.2386, 1e-3);
  EXPECT_NEAR(x.stop, 0.8501, 1e-3);
  EXPECT_EQ(x.count, 5);
  EXPECT_FALSE(x.median_of_nonblack);
  const std::vector<float> e = flip::hdr_flip(r, t, x);
  EXPECT_NEAR(mean_of(e), 0.105430, 0.105430 * kAgreement);
  EXPECT_NEAR(flip::statistics(e).max, 0.619922, 0.619922 * kAgreement);
}

TEST(Flip, MostlyBlackReferenceTakesTheStopFromItsLitPixels) {
  // The paper's stop exposure log2(x85 / median) is infinite when more than
  // half the reference is black (a vkphong render's background).
  flip::RgbImage r = uniform(10, 10, 0, 0, 0);
  for (int p = 0; p < 30; ++p) r.rgb[size_t(p) * 3 + 1] = 0.5f + 0.01f * float(p);
  const flip::Exposures x = flip::hdr_exposures(r);
  EXPECT_TRUE(x.median_of_nonblack);
  EXPECT_TRUE(std::isfinite(x.stop));
  EXPECT_GE(x.count, 2);
}

TEST(Flip, RowsTheSameInBothImagesAreSkippedExactly) {
  // A 4x4 patch on a uniform grey: rows whose whole footprint is the same in
  // both images are skipped (error 0). A crop of the 24x24 around the patch,
  // with a column that differs in every row 12 pixels to its right (beyond the
  // filters' reach of 10) so that no row of the crop is skipped, must give the
  // same errors: on a uniform background the crop's clamped edges read what
  // the full image has there.
  const auto pair = [](int w, int h, int patch, int stripe) {
    flip::RgbImage r = uniform(w, h, 0.3f, 0.3f, 0.3f), t = r;
    for (int y = patch; y < patch + 4; ++y)
      for (int x = patch; x < patch + 4; ++x) t.rgb[(size_t(y) * w + x) * 3] = 0.9f;
    for (int y = 0; stripe >= 0 && y < h; ++y) t.rgb[(size_t(y) * w + stripe) * 3 + 2] = 0.9f;
    return std::make_pair(r, t);
  };
  const auto [fr, ft] = pair(128, 128, 60, -1);
  const auto [cr, ct] = pair(36, 24, 10, 35);
  const std::vector<float> full = flip::ldr_flip(fr, ft), crop = flip::ldr_flip(cr, ct);
  double inside = 0, outside = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float e = full[size_t(y) * 128 + x];
      if (y >= 50 && y < 74 && x >= 50 && x < 74) {
        inside += e;
        ASSERT_NEAR(e, crop[size_t(y - 50) * 36 + (x - 50)], 1e-6) << "at " << x << ", " << y;
      } else {
        outside += e;
      }
    }
  EXPECT_GT(inside, 1.0);   // the patch is seen
  EXPECT_EQ(outside, 0.0);  // beyond the filters' reach nothing is
}

// A decoded RGBA image is read in place (flip_view, stride 4), not copied:
// the errors must be those of its R, G, B copied out, to the bit, over
// several strips (300 columns) and with alpha differing where RGB does not
// (the skip of same rows then compares alpha too: fewer rows skipped, none wrongly).
TEST(Flip, RgbaImageReadInPlaceGivesTheCopysErrors) {
  const int w = 300, h = 40;
  Image r, t;
  for (Image* im : {&r, &t}) {
    im->width = w;
    im->height = h;
    im->channels = {"R", "G", "B", "A"};
    im->pixels.assign(size_t(w) * h * 4, 1.0f);
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t at = (size_t(y) * w + x) * 4 + c;
        r.pixels[at] = hdr_ref(x % 64, y, c);
        t.pixels[at] = y < 12 ? r.pixels[at] : hdr_test(x % 64, y, c);  // the top rows the same: skipped
      }
  t.pixels[(size_t(5) * w + 7) * 4 + 3] = 0.5f;  // alpha only
  FlipSettings settings;
  flip::RgbImage owned_r, owned_t;
  const flip::RgbView vr = flip_view(r, settings, owned_r), vt = flip_view(t, settings, owned_t);
  ASSERT_EQ(vr.stride, 4u);
  ASSERT_TRUE(owned_r.rgb.empty());  // no copy made
  const flip::RgbImage cr = flip_input(r, settings), ct = flip_input(t, settings);
  const flip::Exposures x = flip::hdr_exposures(vr), xc = flip::hdr_exposures(cr);
  ASSERT_EQ(x.start, xc.start);
  ASSERT_EQ(x.stop, xc.stop);
  const std::vector<float> in_place = flip::hdr_flip(vr, vt, x), copied = flip::hdr_flip(cr, ct, xc);
  ASSERT_EQ(in_place, copied);
  EXPECT_GT(mean_of(in_place), 0.01);
  t.pixels[(size_t(20) * w + 9) * 4 + 1] = std::nanf("");
  flip::RgbImage owned;
  EXPECT_THROW(flip_view(t, settings, owned), Error);
}

TEST(Flip, StatisticsAreNearestRank) {
  std::vector<float> e(100);
  for (int i = 0; i < 100; ++i) e[size_t(i)] = float(99 - i) / 100.0f;
  const flip::Statistics s = flip::statistics(e);
  EXPECT_NEAR(s.mean, 0.495, 1e-9);
  EXPECT_FLOAT_EQ(float(s.median), 0.49f);
  EXPECT_FLOAT_EQ(float(s.p99), 0.98f);
  EXPECT_FLOAT_EQ(float(s.max), 0.99f);
}

TEST(Flip, MagmaEndsAreBlackAndPaleYellow) {
  EXPECT_EQ(magma_colour(0.0), (std::array<unsigned char, 3>{0, 0, 4}));
  EXPECT_EQ(magma_colour(1.0), (std::array<unsigned char, 3>{252, 253, 191}));
  EXPECT_EQ(magma_colour(2.0), magma_colour(1.0));
}

TEST(Flip, PreviewModeSeesWhatThePngShows) {
  // Above 1 after the exposure the clamp curve clips: two different HDR values are the same to it.
  Image a{2, 1, {"R", "G", "B"}, {2, 2, 2, 0.25f, 0.25f, 0.25f}}, b{2, 1, {"R", "G", "B"}, {5, 5, 5, 0.25f, 0.25f, 0.25f}};
  FlipSettings preview{FlipMode::Preview};
  preview.tonemap = ToneCurve::Clamp;
  EXPECT_EQ(compare_flip(a, b, preview, {}).stats.max, 0.0);
  EXPECT_GT(compare_flip(a, b, FlipSettings{}, {}).stats.max, 0.0);
  // PBR Neutral (the preview's default) compresses instead: 2 and 5 stay apart.
  preview.tonemap = ToneCurve::Neutral;
  EXPECT_GT(compare_flip(a, b, preview, {}).stats.max, 0.0);
}

// --- The reference implementation's own images, from $VKPHONG_FLIP_IMAGES (a
// folder) or the fetched repository ($VKPHONG_FLIP_REPO, a git dir). Never in
// this repository.

// Files extracted from the git dir, removed when the tests end.
std::vector<std::string>& extracted() {
  static std::vector<std::string> files;
  return files;
}
struct RemoveExtracted : ::testing::Environment {
  void TearDown() override {
    for (const auto& f : extracted()) std::filesystem::remove(f);
  }
};
const auto* const kRemoveExtracted = ::testing::AddGlobalTestEnvironment(new RemoveExtracted);

std::optional<std::string> reference_image(const std::string& name) {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("VKPHONG_FLIP_IMAGES"); dir && *dir) {
    const fs::path p = fs::path(dir) / name;
    return fs::is_regular_file(p) && fs::file_size(p) > 0 ? std::optional<std::string>(p.string()) : std::nullopt;
  }
  const char* repo_env = std::getenv("VKPHONG_FLIP_REPO");
  const std::string repo = repo_env && *repo_env ? repo_env : "/work/.mirror/NVlabs+flip/repo";
  if (!fs::exists(repo)) return std::nullopt;
  const fs::path out = fs::temp_directory_path() / ("vkphong-flip-" + std::to_string(::getpid()) + "-" + name);
  const std::string cmd = "git --git-dir='" + repo + "' show HEAD:images/" + name + " > '" + out.string() + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(out) || fs::file_size(out) == 0) {
    fs::remove(out);
    return std::nullopt;
  }
  extracted().push_back(out.string());
  return out.string();
}

DecodedImage read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_image_bytes(bytes.data(), bytes.size(), uint64_t(1) << 26);
}

flip::RgbImage read_png_linear(const std::string& path) {
  const DecodedImage d = read_png(path);
  flip::RgbImage im{d.width, d.height, std::vector<float>(size_t(d.width) * d.height * 3)};
  for (size_t p = 0; p < size_t(d.width) * d.height; ++p)
    for (int c = 0; c < 3; ++c) im.rgb[p * 3 + c] = srgb8(d.rgba[p * 4 + c]);
  return im;
}

#define SKIP_WITHOUT(var, name)                                                                      \
  const auto var = reference_image(name);                                                            \
  if (!var)                                                                                          \
    GTEST_SKIP() << "images/" name " of NVlabs/flip not found: set VKPHONG_FLIP_IMAGES to a folder " \
                    "holding it, or VKPHONG_FLIP_REPO to a fetched copy of the repository";

TEST(FlipReferenceImages, PosterisedReferencePngAgrees) {
  // A 480x270 crop of reference.png (from x 720, y 400) against itself with
  // every 8-bit code posterised to (v & 0xF0) | 8.
  SKIP_WITHOUT(ref_path, "reference.png");
  const DecodedImage d = read_png(*ref_path);
  ASSERT_GE(d.width, 1200);
  ASSERT_GE(d.height, 670);
  const int w = 480, h = 270, x0 = 720, y0 = 400;
  const auto code = [&](int x, int y, int c) { return d.rgba[(size_t(y + y0) * d.width + size_t(x + x0)) * 4 + c]; };
  const flip::RgbImage r = generated(w, h, [&](int x, int y, int c) { return srgb8(code(x, y, c)); });
  const flip::RgbImage t =
      generated(w, h, [&](int x, int y, int c) { return srgb8((unsigned char)((code(x, y, c) & 0xF0) | 0x08)); });
  const flip::Statistics s = flip::statistics(flip::ldr_flip(r, t));
  EXPECT_NEAR(s.mean, 0.053185, 0.053185 * kAgreement);
  EXPECT_NEAR(s.max, 0.214811, 0.214811 * kAgreement);
}

TEST(FlipReferenceImages, PublishedLdrPairAgrees) {
  SKIP_WITHOUT(ref_path, "reference.png");
  SKIP_WITHOUT(test_path, "test.png");
  // The reference implementation's published mean for this pair (its tests/test.py).
  EXPECT_NEAR(mean_of(flip::ldr_flip(read_png_linear(*ref_path), read_png_linear(*test_path))), 0.159691,
              0.159691 * kAgreement);
}

TEST(FlipReferenceImages, PublishedHdrPairAgrees) {
  SKIP_WITHOUT(ref_path, "reference.exr");
  SKIP_WITHOUT(test_path, "test.exr");
  const FlipComparison f = compare_flip(read_exr(*ref_path), read_exr(*test_path), FlipSettings{}, {});
  // Published: start -12.5423, stop 0.9427, 14 exposures, mean 0.283478.
  EXPECT_NEAR(f.exposures.start, -12.5423, 1e-3);
  EXPECT_NEAR(f.exposures.stop, 0.9427, 1e-3);
  EXPECT_EQ(f.exposures.count, 14);
  EXPECT_NEAR(f.stats.mean, 0.283478, 0.283478 * kAgreement);
}

}  // namespace
}  // namespace vkphong
