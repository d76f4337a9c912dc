// fast-phong against Phong where the answer is known without a reference:
// an orthographic camera with one world unit per pixel and every vertex on a
// pixel centre, so screen space is world space (w = 1) and the rasteriser's
// barycentrics at the sample pixels are exact.
//
// (a) Where the lit value is linear on each triangle (flat normals, a
//     directional light, a Lambert material and a different colour at every
//     vertex), a quadratic interpolant reproduces it: fast-phong = Phong.
// (b) At the six points where fast-phong samples the model (the vertices and
//     the edge midpoints, all pixel centres here) it is Phong there, whatever
//     the field; between them, with a sharp highlight, it is not (checked, so
//     the equality at the samples is not one everything would pass).
//
// Tolerance 1e-5 relative + 1e-6 absolute: both models run the same fp32
// shade() on inputs interpolated in fp32 (relative rounding ~1e-7 per step;
// the highlight's n = 30 amplifies the cosine's rounding 30x, ~3e-6).
// A wrong sample order, weight or midpoint shifts values by percents.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "square_image_fixture.h"

namespace vkphong::test {
namespace {

constexpr int kSize = 64;     // image width = height, pixels
constexpr int kSpacing = 16;  // grid spacing, pixels: even, so edge midpoints are pixel centres
constexpr int kQuads = 3;     // kQuads x kQuads quads, vertices at pixels 8, 24, 40, 56
constexpr int kFirst = (kSize - kQuads * kSpacing) / 2;
constexpr double kRelTol = 1e-5, kAbsTol = 1e-6;

// Pixel (x, y)'s centre in world space for the camera of ortho_scene.
glm::vec3 pixel_centre(int x, int y) { return {x + 0.5f - kSize / 2.0f, kSize / 2.0f - y - 0.5f, 0.0f}; }

// A grid of quads on the z = 0 plane, its vertices at pixel centres, facing an
// orthographic camera on +Z that maps one world unit to one pixel.
Scene ortho_scene(const Material& m, bool flat_normals) {
  Scene scene;
  scene.source = "fast-phong closed form";
  Primitive p;
  p.name = "grid";
  const int n = kQuads + 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const glm::vec3 v = pixel_centre(kFirst + i * kSpacing, kFirst + j * kSpacing);
      p.positions.push_back(v);
      // Leaning away from the centre, strongly, so the normal varies and
      // Phong's field is far from quadratic.
      p.normals.push_back(flat_normals ? glm::vec3(0, 0, 1) : glm::normalize(glm::vec3(v.x / 40.0f, v.y / 40.0f, 1.0f)));
      // A different colour at every vertex (a hash, not a smooth field).
      const float h = float((i * 7 + j * 13) % 11) / 10.0f;
      p.colors.push_back({0.2f + 0.8f * h, 1.0f - 0.7f * h, 0.3f + 0.5f * float((i + 2 * j) % 3) / 2.0f, 1.0f});
    }
  for (int j = 0; j < kQuads; ++j)
    for (int i = 0; i < kQuads; ++i) {
      const uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;  // rows go down the image
      // Counter-clockwise seen from +Z (y up): a (top left), c (below), d, b.
      p.indices.insert(p.indices.end(), {a, c, d, a, d, b});
    }
  scene.primitives.push_back(std::move(p));
  scene.materials.push_back(m);
  scene.ambient = glm::dvec3(0.15, 0.2, 0.25);
  Camera c;
  c.name = "ortho";
  c.projection = Camera::Projection::Orthographic;
  c.camera_to_world = glm::dmat4(1.0);
  c.camera_to_world[3] = glm::dvec4(0, 0, 10.0, 1.0);
  c.xmag = c.ymag = kSize / 2.0;
  c.znear = 0.1;
  c.zfar = 100.0;
  scene.cameras.push_back(c);
  scene.bounds_min = glm::dvec3(-kSize / 2.0, -kSize / 2.0, -1.0);
  scene.bounds_max = glm::dvec3(kSize / 2.0, kSize / 2.0, 1.0);
  return scene;
}

Material material(SpecularModel specular) {
  Material m;
  m.name = "closed form";
  m.ambient = {0.3, 0.2, 0.1};
  m.diffuse = {0.6, 0.5, 0.4};
  m.specular_model = specular;
  if (specular != SpecularModel::None) m.specular = {0.7, 0.7, 0.7};
  m.shininess = 30.0;
  return m;
}

class FastPhongClosedFormTest : public SquareImageTest {};

// |a - b| over R, G, B, relative to b (with the absolute floor), at a pixel both cover.
double excess(const Image& got, const Image& want, int x, int y) {
  EXPECT_GT(got.at(x, y, 3), 0.0f) << "(" << x << "," << y << ")";
  EXPECT_GT(want.at(x, y, 3), 0.0f) << "(" << x << "," << y << ")";
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double g = got.at(x, y, c), w = want.at(x, y, c);
    worst = std::max(worst, std::abs(g - w) / (kRelTol * std::abs(w) + kAbsTol));
  }
  return worst;  // <= 1: within tolerance
}

TEST_F(FastPhongClosedFormTest, EqualsPhongWhereTheLitValueIsLinear) {
  Scene scene = ortho_scene(material(SpecularModel::None), true);
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = glm::normalize(glm::dvec3(0.3, -0.4, -1.0));
  sun.intensity = {1.5, 1.4, 1.3};
  scene.lights.push_back(sun);
  const Image fast = draw(scene, kSize, ShadingModel::FastPhong), phong = draw(scene, kSize, ShadingModel::Phong);
  double worst = 0.0, lo = 1e30, hi = 0.0;
  int pixels = 0;
  // Every pixel inside the grid (one pixel in from its border, where coverage is not in doubt).
  for (int y = kFirst + 1; y < kSize - kFirst - 1; ++y)
    for (int x = kFirst + 1; x < kSize - kFirst - 1; ++x) {
      worst = std::max(worst, excess(fast, phong, x, y));
      lo = std::min(lo, double(phong.at(x, y, 0)));
      hi = std::max(hi, double(phong.at(x, y, 0)));
      ++pixels;
    }
  std::printf("linear field: %d pixels, worst |fast - phong| / tolerance %.3g; red from %.3f to %.3f\n", pixels, worst,
              lo, hi);
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(hi - lo, 0.3);  // the field varies: a constant would prove less
}

TEST_F(FastPhongClosedFormTest, EqualsPhongAtItsSixSamplePointsAndNotBetween) {
  Scene scene = ortho_scene(material(SpecularModel::Phong), false);
  Light lamp;  // close above the grid: the highlight and the falloff vary within each triangle
  lamp.type = LightType::Point;
  lamp.position = {6.0, 4.0, 14.0};
  lamp.intensity = glm::dvec3(300.0);
  scene.lights.push_back(lamp);
  const Image fast = draw(scene, kSize, ShadingModel::FastPhong), phong = draw(scene, kSize, ShadingModel::Phong);
  double at_samples = 0.0, between = 0.0, lo = 1e30, hi = 0.0;
  const int h = kSpacing / 2;
  for (int j = 0; j <= 2 * kQuads; ++j)
    for (int i = 0; i <= 2 * kQuads; ++i) {
      // On the half-spacing lattice every point is a vertex or an edge
      // midpoint (horizontal, vertical or diagonal) of the grid's triangles.
      const int x = kFirst + i * h, y = kFirst + j * h;
      if (i == 0 || j == 0 || i == 2 * kQuads || j == 2 * kQuads) continue;  // the grid's border: coverage in doubt
      at_samples = std::max(at_samples, excess(fast, phong, x, y));
      lo = std::min(lo, double(phong.at(x, y, 0)));
      hi = std::max(hi, double(phong.at(x, y, 0)));
      // A quarter of the spacing away, halfway between samples: no sample there.
      if (i < 2 * kQuads - 1 && j < 2 * kQuads - 1) between = std::max(between, excess(fast, phong, x + h / 2, y + h / 4));
    }
  std::printf("sample points: worst |fast - phong| / tolerance %.3g; between them %.3g; red from %.3f to %.3f\n",
              at_samples, between, lo, hi);
  EXPECT_LE(at_samples, 1.0);
  EXPECT_GT(hi - lo, 0.3);  // lit and varying at the samples: agreeing on a constant would prove less
  EXPECT_GT(between, 100.0);  // the interpolant is not Phong between the samples
}

}  // namespace
}  // namespace vkphong::test
