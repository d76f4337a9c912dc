// Image comparison (idiff's figures and verdicts), the heatmap, and the
// regress manifest, shards and reports: pure code, no device.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include "image/compare.h"
#include "image/heatmap.h"
#include "regress/figures.h"
#include "regress/html.h"
#include "regress/junit.h"
#include "regress/manifest.h"
#include "util/error.h"

namespace fs = std::filesystem;
using namespace vkphong;
using namespace vkphong::regress;

namespace {

Image make(int w, int h, std::vector<std::string> channels, std::vector<float> pixels) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = std::move(channels);
  im.pixels = std::move(pixels);
  return im;
}

// The two 2x1 RGB images the idiff probes used (docs/regression.md): every
// pixel (1, 0.5, 0) against (1.05, 0.52, 0.001).
Image probe_a() { return make(2, 1, {"R", "G", "B"}, {1, 0.5f, 0, 1, 0.5f, 0}); }
Image probe_b() { return make(2, 1, {"R", "G", "B"}, {1.05f, 0.52f, 0.001f, 1.05f, 0.52f, 0.001f}); }

std::string temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("vkphong_compare_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(Compare, FiguresByHand) {
  // Errors 0.1, 0.2, 0.3, 0.4 in one channel of four pixels.
  Image a = make(2, 2, {"Y"}, {0.5f, 0.5f, 0.5f, 0.5f});
  Image b = make(2, 2, {"Y"}, {0.6f, 0.3f, 0.8f, 0.9f});
  CompareResult r = compare_images(a, b, {});
  EXPECT_NEAR(r.mean_error, 0.25, 1e-6);
  EXPECT_NEAR(r.rms_error, std::sqrt((0.01 + 0.04 + 0.09 + 0.16) / 4), 1e-6);
  EXPECT_NEAR(r.psnr, 20 * std::log10(1.0 / r.rms_error), 1e-9);  // peak: max(1, largest value) = 1
  EXPECT_NEAR(r.max_error, 0.4, 1e-6);
  EXPECT_EQ(r.max_x, 1);
  EXPECT_EQ(r.max_y, 1);
  EXPECT_EQ(r.max_channel, "Y");
  EXPECT_EQ(r.fail_pixels, 4u);
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_NEAR(r.pixel_error[2], 0.3, 1e-6);
  // Relative error |a-b| / mean(|a|,|b|): 0.1/0.55, 0.2/0.4, 0.3/0.65, 0.4/0.7.
  EXPECT_NEAR(r.max_relative_error, 0.4 / 0.7, 1e-6);
  EXPECT_NEAR(r.mean_relative_error, (0.1 / 0.55 + 0.5 + 0.3 / 0.65 + 0.4 / 0.7) / 4, 1e-6);
}

TEST(Compare, PeakIsTheLargestValueWhenAboveOne) {
  Image a = make(1, 1, {"Y"}, {1.0f});
  Image b = make(1, 1, {"Y"}, {3.0f});
  CompareResult r = compare_images(a, b, {});
  EXPECT_DOUBLE_EQ(r.peak, 3.0);
  EXPECT_NEAR(r.psnr, 20 * std::log10(3.0 / 2.0), 1e-9);
}

TEST(Compare, IdenticalImagesPassWithInfinitePsnr) {
  CompareResult r = compare_images(probe_a(), probe_a(), {});
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_EQ(r.max_error, 0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(verdict_line(r, {}), "PASS");
}

TEST(Compare, ChannelsMatchByNameInAnyOrder) {
  Image a = make(1, 1, {"R", "G", "B", "A"}, {0.1f, 0.2f, 0.3f, 1});
  Image b = make(1, 1, {"A", "B", "G", "R"}, {1, 0.3f, 0.2f, 0.1f});
  EXPECT_EQ(compare_images(a, b, {}).max_error, 0);
  Image c = make(1, 1, {"R", "G", "B"}, {0.1f, 0.2f, 0.3f});
  EXPECT_THROW(compare_images(a, c, {}), Error);  // A has A, C does not: cannot compare
  EXPECT_EQ(compare_images(a, c, {}, {"R", "G", "B"}).max_error, 0);
  EXPECT_THROW(compare_images(a, c, {}, {"A"}), Error);
}

TEST(Compare, DifferentSizesCannotBeCompared) {
  Image a = make(2, 1, {"Y"}, {0, 0});
  Image b = make(1, 2, {"Y"}, {0, 0});
  try {
    compare_images(a, b, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("different sizes: 2x1 vs 1x2"), std::string::npos);
  }
}

TEST(Compare, NonFiniteMismatchIsAnInfiniteError) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  Image a = make(3, 1, {"Y"}, {nan, inf, 0.5f});
  Image b = make(3, 1, {"Y"}, {nan, inf, nan});
  CompareResult r = compare_images(a, b, {});
  EXPECT_EQ(r.nonfinite_mismatches, 1u);  // NaN matches NaN, Inf matches Inf
  EXPECT_TRUE(std::isinf(r.max_error));
  EXPECT_EQ(r.max_x, 2);
  EXPECT_EQ(r.fail_pixels, 1u);
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

TEST(Compare, OppositeInfinitiesFail) {
  // idiff 2.4 says PASS, max error 0, for +inf against -inf everywhere.
  const float inf = std::numeric_limits<float>::infinity();
  CompareResult r = compare_images(make(2, 1, {"Y"}, {inf, inf}), make(2, 1, {"Y"}, {-inf, -inf}), {});
  EXPECT_EQ(r.nonfinite_mismatches, 2u);
  EXPECT_EQ(r.fail_pixels, 2u);
  EXPECT_TRUE(std::isinf(r.max_error));
  EXPECT_EQ(r.verdict, Verdict::Fail);
  // The same infinity matches.
  EXPECT_EQ(compare_images(make(1, 1, {"Y"}, {-inf}), make(1, 1, {"Y"}, {-inf}), {}).verdict, Verdict::Pass);
}

TEST(Compare, OneInfinitePixelMakesTheMeanInfiniteAndFailsWhateverTheAllowance) {
  const float inf = std::numeric_limits<float>::infinity();
  CompareThresholds lenient;
  lenient.fail_percent = 50;  // one pixel in four would be allowed if it were finite
  lenient.allow_failures = 1;
  CompareResult r = compare_images(make(4, 1, {"Y"}, {inf, 0.5f, 0.5f, 0.5f}), make(4, 1, {"Y"}, {0.5f, 0.5f, 0.5f, 0.5f}),
                                   lenient);
  EXPECT_TRUE(std::isinf(r.mean_error)) << r.mean_error;
  EXPECT_TRUE(std::isinf(r.rms_error)) << r.rms_error;
  EXPECT_TRUE(std::isinf(r.psnr) && r.psnr < 0) << r.psnr;
  EXPECT_EQ(r.nonfinite_mismatches, 1u);
  EXPECT_EQ(r.verdict, Verdict::Fail);
}

// Verdicts that idiff 2.4.7 (Debian 12) printed for the probe pair with these
// options (commands in docs/regression.md).
struct VerdictCase {
  CompareThresholds t;
  Verdict want;
  const char* what;
};

TEST(Compare, VerdictsAsIdiffGaveThem) {
  auto T = [](double fail, double fail_percent = 0, double hard_fail = INFINITY, long long allow = 0,
              double warn = 1e-6, double warn_percent = 0, double hard_warn = INFINITY, double fail_rel = 0) {
    CompareThresholds t;
    t.fail = fail;
    t.fail_percent = fail_percent;
    t.hard_fail = hard_fail;
    t.allow_failures = allow;
    t.warn = warn;
    t.warn_percent = warn_percent;
    t.hard_warn = hard_warn;
    t.fail_relative = fail_rel;
    return t;
  };
  const VerdictCase cases[] = {
      {T(1e-6), Verdict::Fail, "defaults"},
      {T(0.1), Verdict::Pass, "-fail 0.1: warnings alone do not warn"},
      {T(0.1, 0, INFINITY, 0, 1e-6, 0, 0.01), Verdict::Pass, "-fail 0.1 -hardwarn 0.01"},
      {T(0.1, 0, 0.04), Verdict::Pass, "-fail 0.1 -hardfail 0.04: hardfail needs a failing pixel"},
      {T(0.01, 100), Verdict::Warn, "-fail 0.01 -failpercent 100"},
      {T(0.01, 100, 0.04), Verdict::Fail, "-fail 0.01 -failpercent 100 -hardfail 0.04"},
      {T(0.01, 100, 0.05), Verdict::Warn, "-fail 0.01 -failpercent 100 -hardfail 0.05"},
      {T(0.01, 100, INFINITY, 0, 1, 0, 10), Verdict::Pass, "-fail 0.01 -failpercent 100 -warn 1 -hardwarn 10"},
      {T(0.01, 100, INFINITY, 0, 1e-6, 100), Verdict::Pass, "-fail 0.01 -failpercent 100 -warnpercent 100"},
      {T(0.01, 50), Verdict::Fail, "-fail 0.01 -failpercent 50"},
      {T(0.01, 0, INFINITY, 2), Verdict::Pass, "-fail 0.01 -allowfailures 2"},
      {T(0.01, 0, INFINITY, 1), Verdict::Fail, "-fail 0.01 -allowfailures 1"},
      {T(0.01, 100, INFINITY, 1), Verdict::Warn, "-fail 0.01 -allowfailures 1 -failpercent 100"},
      {T(0.01, 0, 0.04, 2), Verdict::Pass, "-fail 0.01 -allowfailures 2 -hardfail 0.04"},
      {T(0.01, 0, INFINITY, 0, 1e-6, 0, INFINITY, 0.045), Verdict::Fail, "-fail 0.01 -failrelative 0.045"},
      {T(0.01, 0, INFINITY, 0, 1e-6, 0, INFINITY, 0.05), Verdict::Pass, "-fail 0.01 -failrelative 0.05"},
  };
  for (const auto& c : cases) EXPECT_EQ(compare_images(probe_a(), probe_b(), c.t).verdict, c.want) << c.what;
  // idiff's figures for the pair: Mean error = 0.0236666, RMS error = 0.0310966, Peak SNR = 30.5695,
  // Max error = 0.05 @ (0, 0, R).
  CompareResult r = compare_images(probe_a(), probe_b(), {});
  EXPECT_EQ(fmt(r.mean_error), "0.0236666");
  EXPECT_EQ(fmt(r.rms_error), "0.0310966");
  EXPECT_EQ(fmt(r.psnr), "30.5695");
  EXPECT_EQ(fmt(r.max_error), "0.05");
  EXPECT_EQ(r.max_x, 0);
  EXPECT_EQ(r.max_channel, "R");
}

TEST(Compare, RejectsNegativeThresholds) {
  CompareThresholds t;
  t.fail = -1;
  EXPECT_THROW(compare_images(probe_a(), probe_b(), t), Error);
}

TEST(Heatmap, ColoursAndLegend) {
  EXPECT_EQ(heat_colour(0, 1), (std::array<unsigned char, 3>{0, 0, 4}));
  EXPECT_EQ(heat_colour(1, 1), (std::array<unsigned char, 3>{252, 255, 164}));
  EXPECT_EQ(heat_colour(5, 1), heat_colour(1, 1));  // above the scale: the top colour
  EXPECT_EQ(heat_colour(INFINITY, 1), (std::array<unsigned char, 3>{0, 255, 255}));
  // Brighter with the error (sum of the channels grows along the ramp).
  int last = -1;
  for (double e = 0; e <= 1.0; e += 0.05) {
    auto c = heat_colour(e, 1);
    EXPECT_GT(c[0] + c[1] + c[2], last) << e;
    last = c[0] + c[1] + c[2];
  }
  CompareResult r = compare_images(probe_a(), probe_b(), {});
  EXPECT_NEAR(heatmap_scale(r, {}), 0.05, 1e-6);
  HeatmapOptions o;
  o.scale_max = 0.2;
  EXPECT_EQ(heatmap_scale(r, o), 0.2);
  const std::string png = temp_dir() + "/heat.png";
  write_heatmap(png, r, o);
  std::ifstream in(png, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes[1], 'P');
  const auto be32 = [&](size_t at) { return bytes[at] << 24 | bytes[at + 1] << 16 | bytes[at + 2] << 8 | bytes[at + 3]; };
  EXPECT_EQ(be32(16), 96);  // padded to fit the legend
  EXPECT_EQ(be32(20), 1 + 3 + 8 + 3 + 7 + 3);  // the image row, then bar and labels
}

TEST(Manifest, ParsesDefaultsCasesAndAssets) {
  const std::string dir = temp_dir();
  write(dir + "/m.json", R"({"vkphong_regress": 1, "assets": "assets-here",
    "defaults": {"size": "64x48", "half": true, "thresholds": {"fail": 0.01, "fail_percent": 1}},
    "cases": [
      {"name": "a", "scene": "s/a.gltf", "shading": "gouraud", "thresholds": {"fail": 0.5, "hard_fail": "inf"}},
      {"name": "b", "scene": "${assets}/x/b.glb", "specular": "blinn", "precision": "fp64", "half": false,
       "options": ["--camera", "1"], "golden": "g/b.exr"}]})");
  unsetenv("VKPHONG_ASSETS");
  Manifest m = load_manifest(dir + "/m.json");
  ASSERT_EQ(m.cases.size(), 2u);
  const Case& a = m.cases[0];
  EXPECT_EQ(a.scene, dir + "/s/a.gltf");
  EXPECT_EQ(a.golden, dir + "/a.exr");
  EXPECT_EQ(a.size, "64x48");
  EXPECT_TRUE(a.half);
  EXPECT_EQ(a.thresholds.fail, 0.5);
  EXPECT_EQ(a.thresholds.fail_percent, 1);
  EXPECT_TRUE(std::isinf(a.thresholds.hard_fail));
  const Case& b = m.cases[1];
  EXPECT_TRUE(b.uses_assets);
  EXPECT_EQ(b.scene, dir + "/assets-here/x/b.glb");
  EXPECT_FALSE(b.half);
  EXPECT_EQ(b.precision, "fp64");
  EXPECT_EQ(b.golden, dir + "/g/b.exr");
  EXPECT_EQ(b.options, (std::vector<std::string>{"--camera", "1"}));
  setenv("VKPHONG_ASSETS", "/elsewhere", 1);
  EXPECT_EQ(load_manifest(dir + "/m.json").cases[1].scene, "/elsewhere/x/b.glb");
  unsetenv("VKPHONG_ASSETS");
}

TEST(Manifest, ErrorsNameTheKey) {
  const std::string dir = temp_dir();
  auto error_of = [&](const std::string& text) {
    write(dir + "/bad.json", text);
    try {
      load_manifest(dir + "/bad.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"cases": []})").find("vkphong_regress"), std::string::npos);
  EXPECT_NE(error_of(R"({"vkphong_regress": 1, "cases": [{"name": "a", "scene": "x", "shadng": "flat"}]})")
                .find("cases[0].shadng: unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"({"vkphong_regress": 1, "cases": [{"name": "a", "scene": "x", "thresholds": {"fail": -1}}]})")
                .find("cases[0].thresholds.fail"), std::string::npos);
  EXPECT_NE(error_of(R"({"vkphong_regress": 1, "cases": [{"name": "a", "scene": "x"}, {"name": "a", "scene": "y"}]})")
                .find("used twice"), std::string::npos);
  EXPECT_NE(error_of(R"({"vkphong_regress": 1, "cases": [{"name": "a/b", "scene": "x"}]})").find("cases[0].name"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"vkphong_regress": 1, "cases": [{"name": "a", "scene": "x", "size": "12"}]})")
                .find("cases[0].size"), std::string::npos);
}

TEST(Shards, PartitionTheCasesDeterministically) {
  for (int n = 1; n <= 5; ++n) {
    std::multiset<size_t> all;
    for (int i = 0; i < n; ++i) {
      auto s = shard_cases(13, i, n);
      EXPECT_EQ(s, shard_cases(13, i, n));
      all.insert(s.begin(), s.end());
    }
    EXPECT_EQ(all.size(), 13u);
    EXPECT_EQ(std::set<size_t>(all.begin(), all.end()).size(), 13u);  // each case in exactly one shard
  }
  EXPECT_EQ(shard_cases(5, 1, 2), (std::vector<size_t>{1, 3}));
  EXPECT_THROW(shard_cases(5, 2, 2), Error);
  EXPECT_THROW(shard_cases(5, 0, 0), Error);
}

TEST(Reports, JunitAndHtmlListEveryCaseFailuresFirst) {
  Case pass_case, fail_case, skip_case;
  pass_case.name = "ok<1>";
  fail_case.name = "broken";
  skip_case.name = "absent";
  for (Case* c : {&pass_case, &fail_case, &skip_case}) c->scene_as_written = "s & t.gltf";
  std::vector<CaseResult> results(3);
  results[0].c = &pass_case;
  results[0].outcome = Outcome::Pass;
  results[0].compare = compare_images(probe_a(), probe_a(), {});
  results[1].c = &fail_case;
  results[1].outcome = Outcome::Fail;
  results[1].compare = compare_images(probe_a(), probe_b(), {});
  results[1].message = verdict_line(*results[1].compare, {});
  results[2].c = &skip_case;
  results[2].outcome = Outcome::Skipped;
  results[2].message = "asset not found";
  const std::string x = junit_xml("suite", results, 1.5);
  EXPECT_NE(x.find("tests=\"3\" failures=\"1\" errors=\"0\" skipped=\"1\""), std::string::npos);
  EXPECT_NE(x.find("name=\"ok&lt;1&gt;\""), std::string::npos);
  EXPECT_NE(x.find("<failure type=\"fail\" message=\"FAILURE: 2 pixels"), std::string::npos);
  EXPECT_NE(x.find("<skipped message=\"asset not found\"/>"), std::string::npos);
  EXPECT_EQ(x.find("s & t"), std::string::npos);  // escaped
  const std::string h = html_report("t", results, 1.5);
  const size_t at_fail = h.find("data-case=\"broken\""), at_pass = h.find("data-case=\"ok&lt;1&gt;\""),
               at_skip = h.find("data-case=\"absent\"");
  ASSERT_NE(at_fail, std::string::npos);
  ASSERT_NE(at_pass, std::string::npos);
  ASSERT_NE(at_skip, std::string::npos);
  EXPECT_LT(at_fail, at_pass);
  EXPECT_LT(at_pass, at_skip);
}
