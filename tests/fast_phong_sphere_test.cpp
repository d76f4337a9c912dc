// fast-phong on a tessellated sphere as the triangles shrink, against the
// double-precision CPU reference on the analytic sphere (bench/exact_sphere.h:
// reference::shade at the ray's hit with the true normal) and against Phong
// on the same mesh.
//
// What a second-order expansion predicts, with h the edge length: its own
// interpolation error (fast-phong - Phong on the mesh) is O(h^3), 8x smaller
// per halving of h; against the exact sphere the mesh itself (chords for arcs,
// interpolated normals) contributes O(h^2), the same as Phong's, so there
// fast-phong's error falls at least 4x per halving and, once the mesh is
// fine enough, tracks Phong's. Gouraud's interpolation error is O(h^2).
//
// The light is at the eye and only pixels well inside the silhouette count
// (N.V > ~0.6), so N.L > 0 there and the field is smooth: a terminator's kink
// would be O(h) for every interpolant.
//
// The rates hold once a triangle is small against the highlight (n = 40, a
// few degrees wide): at 400x400, measured (max over the pixels, absolute)
//   triangles              2,000   8,000  32,000  128,000  512,000
//   |fast-phong - phong|   0.129   0.030  0.0044  6.2e-4   8.2e-5
//   fast-phong vs exact    0.133   0.029  0.0048  6.4e-4   9.4e-5
//   phong vs exact         0.0083  0.0021 5.4e-4  1.3e-4   3.6e-5
//   gouraud vs exact       0.462   0.204  0.067   0.018    0.0046
// so per halving of h from 8,000 triangles the interpolation error falls by
// 6.8, 7.2, 7.5 (-> 8) and Gouraud's by 3.0, 3.7, 4.0 (-> 4). Bounds: more
// than 5.5 for fast-phong (between the orders), less than 5.5 for Gouraud,
// and more than 3 for fast-phong against the exact sphere (at least second
// order, as the mesh's own error is). From 2,000 triangles the first ratio is
// 4.3: too coarse for the asymptotic rate, so the sweep starts at 8,000.
// fast-phong's error is still 2.6x Phong's at 512,000 triangles: its own
// O(h^3) term has a large constant here.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "bench/exact_sphere.h"
#include "bench/procedural.h"
#include "square_image_fixture.h"

namespace vkphong::test {
namespace {

constexpr int kSize = 400;

struct Errors {
  double fast_exact = 0, phong_exact = 0, gouraud_exact = 0, fast_phong = 0;
};

// Max |a - b| over R, G, B at the pixels within 0.8 of the silhouette's radius.
class Comparer {
 public:
  explicit Comparer(const Image& exact) {
    long covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) covered += exact.at(x, y, 3) > 0.5f;
    radius_ = std::sqrt(double(covered) / M_PI);
  }
  double max_difference(const Image& a, const Image& b) const {
    double worst = 0.0;
    int pixels = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (std::hypot(x + 0.5 - kSize / 2.0, y + 0.5 - kSize / 2.0) > 0.8 * radius_) continue;
        EXPECT_GT(a.at(x, y, 3), 0.0f);
        EXPECT_GT(b.at(x, y, 3), 0.0f);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.at(x, y, c) - b.at(x, y, c))));
        ++pixels;
      }
    EXPECT_GT(pixels, kSize * kSize / 5);
    return worst;
  }

 private:
  double radius_ = 0;
};

class FastPhongSphereTest : public SquareImageTest {};

TEST_F(FastPhongSphereTest, ErrorFallsAtTheRateOfASecondOrderExpansion) {
  // Each count 4x the last: the edge length halves.
  const size_t triangles[] = {8000, 32000, 128000, 512000};
  constexpr int kSteps = 4;
  Errors e[kSteps];
  for (int k = 0; k < kSteps; ++k) {
    bench::ProceduralSpec spec;
    spec.triangles = triangles[k];
    spec.lights = 1;
    Scene scene = bench::make_procedural_scene(spec);
    scene.lights[0].position = scene.cameras[0].eye();  // a headlight: no terminator inside the silhouette
    const Image exact = bench::exact_sphere_image(scene, scene.cameras[0], kSize, kSize, std::nullopt);
    const Image fast = draw(scene, kSize, ShadingModel::FastPhong), phong = draw(scene, kSize, ShadingModel::Phong),
                gouraud = draw(scene, kSize, ShadingModel::Gouraud);
    // The same pixels as Phong, up to a few at the silhouette: lavapipe's
    // geometry-shader path rasterises a grazing edge a hair differently (2 of
    // ~55,000 at 32,000 triangles, at the top of the disc, with or without the
    // back-face culling in fast_phong.geom: that culling drops nothing drawn).
    int coverage_differs = 0, covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        coverage_differs += (fast.at(x, y, 3) > 0.0f) != (phong.at(x, y, 3) > 0.0f);
        covered += phong.at(x, y, 3) > 0.0f;
      }
    EXPECT_LE(coverage_differs, covered / 10000) << triangles[k];
    const Comparer cmp(exact);
    e[k] = {cmp.max_difference(fast, exact), cmp.max_difference(phong, exact), cmp.max_difference(gouraud, exact),
            cmp.max_difference(fast, phong)};
    std::printf("%6zu triangles: max error vs exact sphere: fast-phong %.3g, phong %.3g, gouraud %.3g; "
                "|fast-phong - phong| %.3g\n",
                triangles[k], e[k].fast_exact, e[k].phong_exact, e[k].gouraud_exact, e[k].fast_phong);
    EXPECT_LT(e[k].fast_exact, e[k].gouraud_exact) << triangles[k];
  }
  for (int k = 0; k + 1 < kSteps; ++k) {
    const double interpolation = e[k].fast_phong / e[k + 1].fast_phong, exact = e[k].fast_exact / e[k + 1].fast_exact;
    std::printf("halving h from %zu triangles: |fast-phong - phong| / %.2f, fast-phong vs exact / %.2f, "
                "gouraud vs exact / %.2f\n",
                triangles[k], interpolation, exact, e[k].gouraud_exact / e[k + 1].gouraud_exact);
    EXPECT_GT(interpolation, 5.5) << triangles[k];
    EXPECT_GT(exact, 3.0) << triangles[k];
    // The measure tells the orders apart: the linear interpolant's error falls slower.
    EXPECT_LT(e[k].gouraud_exact / e[k + 1].gouraud_exact, 5.5) << triangles[k];
  }
}

}  // namespace
}  // namespace vkphong::test
