// The hybrid shading model (docs/shading-hybrid.md) against Phong and Gouraud
// rendered by the same device: per triangle, its specular must be Phong's
// (flagged: a highlight above the threshold can fall there) or Gouraud's
// (not flagged), never a mixture; its other terms are Gouraud's everywhere;
// and the bound is conservative: wherever Phong's specular exceeds the
// threshold, hybrid has Phong's.
//
// Tolerances. Flagged triangles run the same shade() on the same interpolated
// position and normal as phong.frag, so they may differ only by rounding in
// the varyings' path (measured: see kSameCode); the non-specular terms are the
// same vertex computation as gouraud.vert, interpolated. Unflagged triangles
// may differ from Phong by at most the threshold 2^-12 (both lie in [0, bound]).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "plane_scene.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

// hybrid.geom's kHighlightThreshold (shaders/highlight_bound.glsl).
constexpr double kThreshold = 1.0 / 4096.0;
// The same code on the same inputs, fp32: relative to the value, floor 1e-6.
constexpr double kSameCode = 1e-5;

json node_at(double x, double y, double z) { return {{"translation", {x, y, z}}}; }

// The floor only absorbs underflow: Gouraud and Phong differ by far more where the highlight is faint.
double close_to(double a, double b) { return std::abs(a - b) <= kSameCode * std::abs(b) + 1e-30; }

struct Renders {
  Image hybrid, phong, gouraud;
};

class HybridTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("hybrid");
  }
  Renders render_all(const PlaneSetup& s, Precision p = Precision::Fp32) {
    scene_ = load_gltf(write_plane_scene(s, dir_ + "/plane.gltf"));
    Renders r;
    for (ShadingModel m : {ShadingModel::Hybrid, ShadingModel::Phong, ShadingModel::Gouraud}) {
      RenderSettings settings;
      settings.width = s.width;
      settings.height = s.height;
      settings.shading = m;
      settings.precision = p;
      settings.aov = true;
      Image img = render(scene_, settings).image;
      (m == ShadingModel::Hybrid ? r.hybrid : m == ShadingModel::Phong ? r.phong : r.gouraud) = std::move(img);
    }
    return r;
  }
  // Per pixel well inside a triangle (every barycentric >= 0.02, so that
  // rasterisation and the ray agree on which): the triangle's index.
  std::vector<std::pair<std::pair<int, int>, int>> interior_pixels(const PlaneSetup& s) const {
    const TestMesh mesh = plane_mesh(s);
    const Camera& camera = scene_.cameras.at(0);
    std::vector<std::pair<std::pair<int, int>, int>> out;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        Ray ray = pixel_ray(camera, s.width, s.height, x, y);
        const glm::dvec3 p = ray.origin + (-ray.origin.z / ray.direction.z) * ray.direction;
        if (std::abs(p.x) > 0.99 * s.scale || std::abs(p.y) > 0.99 * s.scale) continue;
        TriangleHit h = locate(mesh, p);
        if (std::min({h.bary.x, h.bary.y, h.bary.z}) < 0.02) continue;
        for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
          if (mesh.indices[3 * t] == h.tri[0] && mesh.indices[3 * t + 1] == h.tri[1] && mesh.indices[3 * t + 2] == h.tri[2])
            out.push_back({{x, y}, int(t)});
      }
    return out;
  }
  static double at(const Image& img, const std::string& channel, int x, int y) {
    return img.at(x, y, img.channel_index(channel));
  }
  // Whether the pixel's specular (all three channels) is Phong's / Gouraud's.
  static bool specular_is(const Image& hybrid, const Image& other, int x, int y) {
    for (const char* c : {"specular.R", "specular.G", "specular.B"})
      if (!close_to(at(hybrid, c, x, y), at(other, c, x, y))) return false;
    return true;
  }

  std::string dir_;
  Scene scene_;
};

// A 2 x 2 grid (8 large triangles), a highlight (n = 30) from a low point light
// in the middle of one triangle, where none of its vertices sees it. Measured:
// 6 of the 8 triangles flagged (the bound is loose on two with peaks of 4e-8
// and 3e-6), one told apart as Gouraud's (its specular ~1e-8, not Phong's).
PlaneSetup highlight_in_one_triangle() {
  PlaneSetup s;
  s.width = 128;
  s.height = 96;
  s.grid = 2;
  s.tilted_normals = true;
  s.material = common_material("PHONG", {0, 0, 0}, {0.5f, 0.4f, 0.3f}, {0.8f, 0.8f, 0.8f}, 30.0);
  // Triangle (0,0)-(1,0)-(1,1) of the upper right quad: its centroid is (2/3, 1/3).
  s.lights.push_back({{{"type", "point"}, {"intensity", 1.0}}, node_at(0.62, 0.30, 0.6)});
  return s;
}

TEST_F(HybridTest, PhongOnFlaggedTrianglesGouraudElsewhere) {
  PlaneSetup s = highlight_in_one_triangle();
  Renders r = render_all(s);
  auto pixels = interior_pixels(s);
  ASSERT_GT(pixels.size(), size_t(s.width * s.height / 4));
  // Per triangle: how many pixels have Phong's specular, Gouraud's, and the peak of Phong's.
  std::vector<int> phong_like(8, 0), gouraud_like(8, 0), pixels_of(8, 0);
  std::vector<double> peak(8, 0.0);
  double worst_rest = 0.0;
  for (auto& [xy, t] : pixels) {
    auto [x, y] = xy;
    ++pixels_of[t];
    // Gouraud's specular is a linear interpolation: where it equals Phong's
    // too (no highlight at all), the pixel says nothing about the flag.
    const bool p = specular_is(r.hybrid, r.phong, x, y), g = specular_is(r.hybrid, r.gouraud, x, y);
    if (p && !g) ++phong_like[t];
    if (g && !p) ++gouraud_like[t];
    EXPECT_TRUE(p || g) << "pixel " << x << "," << y << " has neither model's specular";
    peak[t] = std::max(peak[t], at(r.phong, "specular.R", x, y));
    // Every other term is Gouraud's.
    for (const char* l : {"emission", "ambient", "diffuse", "transmitted"})
      for (const char* c : {".R", ".G", ".B"}) {
        const double h = at(r.hybrid, std::string(l) + c, x, y), g2 = at(r.gouraud, std::string(l) + c, x, y);
        worst_rest = std::max(worst_rest, std::abs(h - g2) / std::max(std::abs(g2), 1e-6));
      }
  }
  EXPECT_LT(worst_rest, kSameCode);
  const int hot = int(std::max_element(peak.begin(), peak.end()) - peak.begin());
  int flagged = 0;
  for (int t = 0; t < 8; ++t) {
    std::printf("triangle %d: %d pixels, Phong-like %d, Gouraud-like %d, Phong's peak specular %.3g\n", t, pixels_of[t],
                phong_like[t], gouraud_like[t], peak[t]);
    // One decision per triangle, never a mixture.
    EXPECT_TRUE(phong_like[t] == 0 || gouraud_like[t] == 0) << "triangle " << t;
    if (phong_like[t] > 0) ++flagged;
  }
  // The highlight's triangle is flagged, and Gouraud alone would have missed it.
  EXPECT_GT(phong_like[hot], pixels_of[hot] / 2);
  EXPECT_GT(peak[hot], 0.5);
  double gouraud_peak = 0.0;
  for (auto& [xy, t] : pixels)
    if (t == hot) gouraud_peak = std::max(gouraud_peak, at(r.gouraud, "specular.R", xy.first, xy.second));
  EXPECT_LT(gouraud_peak, 0.25 * peak[hot]);
  // The far triangles are not: hybrid has Gouraud's specular there, which differs from Phong's.
  EXPECT_LT(flagged, 8);
  int told_apart = 0;
  for (int t = 0; t < 8; ++t) told_apart += gouraud_like[t];
  EXPECT_GT(told_apart, 100);
}

// The bound never misses: random close and far point lights, directional
// lights, spots, Phong and Blinn highlights, shininess 2 to 500, tilted
// normals, a 4 x 4 grid. Wherever Phong's specular is above the threshold,
// hybrid has it; everywhere, hybrid is within the threshold of Phong.
TEST_F(HybridTest, TheBoundNeverMissesAHighlight) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  size_t above = 0, flagged_pixels = 0, total = 0;
  for (int trial = 0; trial < 12; ++trial) {
    PlaneSetup s;
    s.width = 96;
    s.height = 72;
    s.grid = 4;
    const double shininess = std::exp2(1.0 + 8.0 * 0.5 * (u(rng) + 1.0));
    s.material = common_material(trial % 2 ? "BLINN" : "PHONG", {0.1f, 0.1f, 0.1f}, {0.4f, 0.4f, 0.4f},
                                 {0.5f, 0.6f, 0.7f}, shininess, trial % 3 == 0 ? json{{"specularWeight", "schlick"}} : json());
    for (int i = 0; i < 3; ++i) {
      json node = node_at(1.2 * u(rng), 1.2 * u(rng), 0.05 + 0.75 * (u(rng) + 1.0));
      switch ((trial + i) % 3) {
        case 0: s.lights.push_back({{{"type", "point"}, {"intensity", 0.5}}, node}); break;
        case 1: s.lights.push_back({{{"type", "spot"}, {"intensity", 1.0}, {"spot", {{"outerConeAngle", 0.8}}}}, node}); break;
        default: {  // down -Z, tilted by up to ~0.6 rad
          glm::dvec4 q = glm::normalize(glm::dvec4(0.3 * u(rng), 0.3 * u(rng), 0.0, 1.0));
          s.lights.push_back({{{"type", "directional"}, {"intensity", 0.6}}, {{"rotation", {q.x, q.y, q.z, q.w}}}});
        }
      }
    }
    Renders r = render_all(s);
    const Image& h = r.hybrid;
    for (int y = 0; y < h.height; ++y)
      for (int x = 0; x < h.width; ++x) {
        if (h.at(x, y, 3) == 0.0f) continue;
        ++total;
        bool any_above = false;
        for (const char* c : {"specular.R", "specular.G", "specular.B"}) {
          const double ph = at(r.phong, c, x, y), hy = at(h, c, x, y);
          // Unflagged: both in [0, bound] with bound <= threshold.
          ASSERT_LE(std::abs(hy - ph), kThreshold * (1 + kSameCode) + 1e-7)
              << "trial " << trial << " pixel " << x << "," << y << " " << c << ": phong " << ph << " hybrid " << hy;
          any_above |= ph > kThreshold * (1 + kSameCode) + 1e-7;
        }
        if (any_above) {
          ++above;
          ASSERT_TRUE(specular_is(h, r.phong, x, y)) << "trial " << trial << " pixel " << x << "," << y;
        }
        if (specular_is(h, r.phong, x, y) && !specular_is(h, r.gouraud, x, y)) ++flagged_pixels;
      }
  }
  std::printf("%zu covered pixels, %zu with Phong's specular above the threshold, %zu told apart as flagged\n", total,
              above, flagged_pixels);
  EXPECT_GT(above, total / 10);  // the trials really have highlights
}

TEST_F(HybridTest, DoubleSidedBackFacesUseTheFlippedNormalsCone) {
  PlaneSetup s = highlight_in_one_triangle();
  s.reversed_winding = true;
  s.material["doubleSided"] = true;
  Renders r = render_all(s);
  double worst = 0.0, peak = 0.0;
  for (auto& [xy, t] : interior_pixels(s)) {
    auto [x, y] = xy;
    const double ph = at(r.phong, "specular.R", x, y);
    peak = std::max(peak, ph);
    if (ph > kThreshold) {
      EXPECT_TRUE(specular_is(r.hybrid, r.phong, x, y)) << x << "," << y;
    }
    worst = std::max(worst, std::abs(at(r.hybrid, "specular.R", x, y) - ph));
  }
  EXPECT_GT(peak, 0.5);
  EXPECT_LE(worst, kThreshold * (1 + kSameCode) + 1e-7);
}

TEST_F(HybridTest, Fp64AndFp16FlagTheHighlight) {
  // fp64: the same guarantee. fp16: Phong's own fp16 rounding (4.9e-4 relative per
  // operation, amplified by n = 30) exceeds kSameCode, so only that the highlight's
  // triangle is shaded per fragment: hybrid's peak near Phong's, far above Gouraud's.
  PlaneSetup s = highlight_in_one_triangle();
  for (Precision p : {Precision::Fp64, Precision::Fp16}) {
    Renders r = render_all(s, p);
    double hp = 0.0, pp = 0.0, gp = 0.0, worst = 0.0;
    for (auto& [xy, t] : interior_pixels(s)) {
      auto [x, y] = xy;
      hp = std::max(hp, at(r.hybrid, "specular.R", x, y));
      pp = std::max(pp, at(r.phong, "specular.R", x, y));
      gp = std::max(gp, at(r.gouraud, "specular.R", x, y));
      if (p == Precision::Fp64 && at(r.phong, "specular.R", x, y) > kThreshold)
        worst = std::max(worst, std::abs(at(r.hybrid, "specular.R", x, y) - at(r.phong, "specular.R", x, y)));
    }
    EXPECT_NEAR(hp, pp, 0.02 * pp) << to_string(p);
    EXPECT_LT(gp, 0.25 * pp) << to_string(p);
    if (p == Precision::Fp64) {
      EXPECT_LT(worst, 1e-6);
    }
  }
}

}  // namespace
}  // namespace vkphong::test
