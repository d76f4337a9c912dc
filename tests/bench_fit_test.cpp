// The bench's cost-model fit and error metrics on synthetic data (no device).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "bench/cost_model.h"
#include "bench/error_metrics.h"
#include "bench/run_fits.h"
#include "bench/report.h"
#include "bench/runner.h"

namespace vkphong::bench {
namespace {

TEST(CostModel, RecoversKnownCoefficientsExactly) {
  const double t0 = 0.8, a = 95e-6, b = 2.5e-6;
  std::vector<CostSample> s;
  for (double v : {60.0, 600.0, 6e3, 6e4, 6e5, 6e6})
    for (double l : {1.0, 4.0, 64.0}) {
      const double f = 1e6 + 0.01 * v;
      s.push_back({t0 + a * v + b * f * l, v, f, l});
    }
  auto fit = fit_cost_model(s, false);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->t0, t0, 1e-6);
  EXPECT_NEAR(fit->a, a, 1e-12);
  EXPECT_NEAR(fit->b, b, 1e-12);
  EXPECT_LT(fit->rms_residual, 1e-6);
  EXPECT_NEAR(fit->r2, 1.0, 1e-12);
}

TEST(CostModel, RecoversCoefficientsUnderNoiseAndReportsResiduals) {
  const double t0 = 2.0, a = 1e-4, c = 2e-6, b = 3e-6;
  std::vector<CostSample> s;
  unsigned seed = 12345;
  auto noise = [&] {  // deterministic, +-1% multiplicative
    seed = seed * 1103515245u + 12345u;
    return 1.0 + 0.02 * ((seed >> 8) / double(1u << 24) - 0.5);
  };
  for (double v : {100.0, 1e3, 1e4, 1e5, 1e6})
    for (double l : {1.0, 2.0, 8.0, 32.0}) {
      const double f = 5e5;
      s.push_back({(t0 + a * v + c * v * l + b * f * l) * noise(), v, f, l});
    }
  auto fit = fit_cost_model(s, true);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->a, a, 0.05 * a);
  EXPECT_NEAR(fit->c, c, 0.05 * c);
  EXPECT_NEAR(fit->b, b, 0.05 * b);
  ASSERT_EQ(fit->residuals.size(), s.size());
  for (size_t i = 0; i < s.size(); ++i)
    EXPECT_NEAR(fit->residuals[i], s[i].ms - fit->predict(s[i].vertices, s[i].fragments, s[i].lights), 1e-12);
}

TEST(CostModel, TooFewSamplesOrSingular) {
  EXPECT_FALSE(fit_cost_model({{1, 1, 1, 1}, {2, 2, 2, 1}}, false));
  // Vertices and fragments*lights proportional: singular.
  EXPECT_FALSE(fit_cost_model({{1, 1, 1, 1}, {2, 2, 2, 1}, {3, 3, 3, 1}, {4, 4, 4, 1}}, false));
}

TEST(CostModel, Crossover) {
  CostFit g, p;  // Gouraud: cheap fixed cost, dear per vertex; Phong: the reverse
  g.t0 = 1;
  g.a = 1e-4;
  p.t0 = 1;
  p.a = 5e-5;
  p.b = 1e-6;
  auto v = crossover_vertices(g, p, 1e6, 1);  // 1 + 1e-4 V = 1 + 5e-5 V + 1 -> V = 2e4
  ASSERT_TRUE(v);
  EXPECT_NEAR(*v, 2e4, 1e-6);
  EXPECT_FALSE(crossover_vertices(p, g, 1e6, 1));
}

Image rgba(int w, int h, float value, float alpha) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = {"R", "G", "B", "A"};
  for (int i = 0; i < w * h; ++i) im.pixels.insert(im.pixels.end(), {value, value, value, alpha});
  return im;
}

TEST(ErrorMetrics, IdenticalIsZeroAndKnownOffset) {
  Image a = rgba(10, 10, 0.5f, 1), b = rgba(10, 10, 0.5f, 1);
  auto e = compare_images(a, b, "same");
  EXPECT_EQ(e.rmse, 0);
  EXPECT_EQ(e.max_rel, 0);
  EXPECT_EQ(e.compared_pixels, 100u);
  a.pixels[0] = 0.6f;  // one channel of one pixel: rel 0.2
  e = compare_images(a, b, "one");
  EXPECT_NEAR(e.max_rel, 0.2, 1e-6);
  EXPECT_NEAR(e.rmse, std::sqrt(0.01 / 300), 1e-7);
  EXPECT_EQ(e.p99_rel, 0);  // 1 pixel in 100 is above the 99th percentile
  b.pixels[3] = 0;          // uncovered in the reference
  e = compare_images(a, b, "cov");
  EXPECT_EQ(e.coverage_mismatch, 1u);
  EXPECT_EQ(e.compared_pixels, 99u);
}

TEST(Summary, MedianMinMax) {
  auto s = summarize({3, 1, 2, 10});
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 10);
}

// The text table's columns line up whatever the names' lengths: every column
// of every row starts where its header does (reduced-normals/uber, a long
// scene path and phong-fp64-mesh were wider than their columns).
TEST(BenchTable, ColumnsLineUpForLongNames) {
  BenchReport report;
  for (const char* shading : {"phong", "reduced-normals"})
    for (const char* pipeline : {"specialised", "uber"}) {
      RunResult r;
      r.scene = std::string("scenes/") + shading + "/a-rather-long-file-name.gltf";
      r.shading = shading;
      r.pipeline = pipeline;
      r.width = 1920;
      r.height = 1080;
      r.errors.push_back({});
      r.errors.back().reference = "phong-fp64-mesh";
      report.runs.push_back(r);
    }
  std::istringstream table(to_table(report));
  std::string line;
  std::getline(table, line);  // device:
  std::getline(table, line);
  const std::string header = line;
  size_t rows = 0;
  while (std::getline(table, line) && line.rfind("fit ", 0) != 0) {
    ++rows;
    // The left-aligned columns (scene, shading, gpu, cpu, reference) start where their headers do.
    for (const char* name : {"shading", "gpu ms", "cpu ms", "reference"}) {
      const size_t at = header.find(name);
      ASSERT_NE(at, std::string::npos);
      EXPECT_NE(line[at], ' ') << name << " in\n" << header << "\n" << line;
      EXPECT_EQ(line[at - 1], ' ') << name << " in\n" << header << "\n" << line;
    }
    EXPECT_EQ(line.size(), header.size()) << "\n" << header << "\n" << line;  // right-aligned columns end alike
  }
  EXPECT_EQ(rows, 4u);
}

}  // namespace
}  // namespace vkphong::bench
