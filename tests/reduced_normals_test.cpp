// reduced-normals (normals at alternate pixels) against Phong and the CPU
// reference. With step 2 the lattice is the checkerboard (x + y) even: there
// the model IS Phong (the G-buffer holds exactly the fragment shader's inputs
// and the compute pass calls the same shade()); off the lattice a pixel is the
// mean of the adjacent lattice pixels of the pair(s) on its own surface, else
// Phong. Every claim is checked pixel by pixel; docs/shading-reduced-normals.md.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "frame/prepared_frame.h"
#include "gltf_writer.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

// Lattice pixels against Phong: both evaluate shade() on bit-identical fp32
// inputs read from the same uniform buffers (the Phong frames here are drawn
// without baked constants, which lavapipe folds a few ulps differently), and
// on lavapipe the compute and fragment compilations agree to the bit
// (measured): exactly equal. (A driver that contracted the arithmetic
// differently per stage would need a few ulps here.)
constexpr double kLatticeRel = 0.0;
// Interpolated pixels against the mean of the Phong neighbours: one or two
// fp32 additions and a scale by 1/2 or 1/4, plus the lattice tolerance.
constexpr double kMeanRel = 1e-6;

double rel(double got, double want) { return std::abs(got - want) / std::max(std::abs(want), 1e-6); }

class ReducedNormalsTest : public DeviceTest {
 protected:
  struct Frame {
    Image image;
    FrameStats stats;
  };
  Frame draw(const Scene& scene, ShadingModel model, int w, int h, bool aov = false) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.shading = model;
    s.aov = aov;
    s.max_baked_materials = 0;  // see kLatticeRel
    auto frame = renderer_->prepare(scene, s);
    Frame f;
    f.stats = frame->draw();
    f.image = frame->read_image();
    return f;
  }
};

PlaneSetup smooth_plane() {
  PlaneSetup s;
  s.width = 96;
  s.height = 72;
  s.grid = 3;
  s.tilted_normals = true;  // the normal field curves: the lighting is not linear across the square
  s.material = common_material("PHONG", {0.1f, 0.2f, 0.3f}, {0.5f, 0.4f, 0.3f}, {0.6f, 0.6f, 0.6f}, 20.0);
  s.lights.push_back({{{"type", "point"}, {"color", {1.0, 0.9, 0.8}}, {"intensity", 2.0}},
                      {{"translation", {0.4, 0.6, 1.2}}}});
  s.ambient = glm::dvec3(0.2);
  return s;
}

// On a smooth surface: lattice pixels equal Phong; every off-lattice pixel whose
// four neighbours lie well inside the square is the mean of those four Phong
// pixels; and its error against the CPU reference is bounded by what the mean
// of adjacent samples can miss, a quarter of the discrete Laplacian of the
// exact image (Taylor: (f(-1) + f(1)) / 2 - f(0) = f''/2 + O(h^4) per axis),
// plus the Phong-vs-reference tolerance of the closed-form tests (1e-4).
TEST_F(ReducedNormalsTest, OnASmoothSurfaceLatticeIsPhongAndTheRestTheMeanOfItsNeighbours) {
  const PlaneSetup s = smooth_plane();
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("reduced") + "/smooth.gltf"));
  const Frame phong = draw(scene, ShadingModel::Phong, s.width, s.height);
  const Frame reduced = draw(scene, ShadingModel::ReducedNormals, s.width, s.height);
  const std::vector<PixelReference> refs = phong_reference(scene, s, 0.05);
  std::vector<const PixelReference*> at(size_t(s.width) * s.height, nullptr);
  for (const PixelReference& r : refs) at[size_t(r.y) * s.width + r.x] = &r;
  auto ref = [&](int x, int y, int c) { return at[size_t(y) * s.width + x]->terms.total()[c]; };
  auto inside = [&](int x, int y) {
    return x >= 1 && y >= 1 && x + 1 < s.width && y + 1 < s.height && at[size_t(y) * s.width + x] &&
           at[size_t(y) * s.width + x - 1] && at[size_t(y) * s.width + x + 1] && at[size_t(y - 1) * s.width + x] &&
           at[size_t(y + 1) * s.width + x];
  };
  double worst_lattice = 0.0, worst_mean = 0.0, worst_error = 0.0, worst_ratio = 0.0;
  size_t lattice = 0, interpolated = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      ASSERT_EQ(reduced.image.at(x, y, 3), phong.image.at(x, y, 3)) << "coverage at " << x << "," << y;
      if (phong.image.at(x, y, 3) == 0.0f) continue;
      if ((x + y) % 2 == 0) {
        ++lattice;
        for (int c = 0; c < 3; ++c)
          worst_lattice = std::max(worst_lattice, rel(reduced.image.at(x, y, c), phong.image.at(x, y, c)));
        continue;
      }
      if (!inside(x, y)) continue;
      ++interpolated;
      for (int c = 0; c < 3; ++c) {
        const double mean = 0.25 * (double(phong.image.at(x - 1, y, c)) + phong.image.at(x + 1, y, c) +
                                    phong.image.at(x, y - 1, c) + phong.image.at(x, y + 1, c));
        const double got = reduced.image.at(x, y, c);
        worst_mean = std::max(worst_mean, rel(got, mean));
        const double exact = ref(x, y, c);
        const double laplacian = ref(x - 1, y, c) + ref(x + 1, y, c) + ref(x, y - 1, c) + ref(x, y + 1, c) - 4 * exact;
        const double bound = 0.25 * std::abs(laplacian) + 1e-4 * exact + 1e-6;
        worst_error = std::max(worst_error, std::abs(got - exact));
        worst_ratio = std::max(worst_ratio, std::abs(got - exact) / bound);
        EXPECT_LE(std::abs(got - exact), bound) << x << "," << y << " channel " << c;
      }
    }
  std::printf("lattice %zu px: max rel vs Phong %.3g; interior off-lattice %zu px: max rel vs mean of 4 %.3g, "
              "max abs error vs reference %.3g (%.2f of the bound)\n",
              lattice, worst_lattice, interpolated, worst_mean, worst_error, worst_ratio);
  EXPECT_LE(worst_lattice, kLatticeRel);
  EXPECT_LE(worst_mean, kMeanRel);
  // The interpolation is real: off the lattice the image is not Phong's.
  EXPECT_GT(worst_error, 1e-5);
  // Every covered off-lattice pixel is counted once, interpolated or lit itself.
  size_t off_lattice = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) off_lattice += (x + y) % 2 == 1 && phong.image.at(x, y, 3) > 0.0f;
  EXPECT_EQ(reduced.stats.reduced_interpolated + reduced.stats.reduced_fallback, off_lattice);
  EXPECT_GT(interpolated, off_lattice / 2);  // the interior checks above saw most of the square
  EXPECT_GT(reduced.stats.reduced_fallback, 0u);  // the square's outline
  EXPECT_GT(reduced.stats.cs_invocations, size_t(s.width * s.height) / 2);
}

// Three surfaces, each lit in one colour channel only (diffuse red, green or
// blue, no ambient, no specular), so a pixel's non-zero channel names its
// surface: a red square and a green square meeting edge to edge in one plane
// (a material edge the normal and depth tests cannot see), a blue square in
// front of both (silhouettes over another surface), the background around.
// From Phong's image alone the test predicts, per off-lattice pixel, which
// neighbour pairs lie on its surface, and checks the reduced image: the mean
// of those pairs, or exactly Phong where there is none; the GPU's fallback
// count equals the predicted one; and no channel is lit where Phong's is 0.
TEST_F(ReducedNormalsTest, NoColourBleedsAcrossMaterialEdgesOrSilhouettes) {
  GltfWriter w;
  auto square = [](float x0, float y0, float half, float z) {
    TestMesh m = grid_plane(half, 2, z);
    for (glm::vec3& p : m.positions) p += glm::vec3(x0, y0, 0.0f);
    return m;
  };
  const int red = w.add_common_material("LAMBERT", {0, 0, 0}, {0.8f, 0, 0}, {0, 0, 0}, 1.0);
  const int green = w.add_common_material("LAMBERT", {0, 0, 0}, {0, 0.7f, 0}, {0, 0, 0}, 1.0);
  const int blue = w.add_common_material("LAMBERT", {0, 0, 0}, {0, 0, 0.9f}, {0, 0, 0}, 1.0);
  w.add_node({{"mesh", w.add_mesh(square(-0.5f, 0.0f, 0.5f, 0.0f), red)}});
  w.add_node({{"mesh", w.add_mesh(square(0.5f, 0.0f, 0.5f, 0.0f), green)}});
  w.add_node({{"mesh", w.add_mesh(square(0.1f, -0.2f, 0.3f, 0.4f), blue)}});
  const int light = w.add_light({{"type", "point"}, {"intensity", 3.0}});
  w.add_node({{"translation", {0.2, 0.3, 2.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  constexpr int kW = 101, kH = 67;  // odd sizes: the lattice's last column and row differ
  w.json()["cameras"] = {{{"type", "perspective"},
                          {"perspective", {{"yfov", 0.9}, {"znear", 0.1}, {"aspectRatio", double(kW) / kH}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 2.5}}});
  Scene scene = load_gltf(w.write(make_temp_dir("reduced") + "/edges.gltf"));
  const Frame phong = draw(scene, ShadingModel::Phong, kW, kH);
  const Frame reduced = draw(scene, ShadingModel::ReducedNormals, kW, kH);

  auto label = [&](int x, int y) {  // -1: outside or uncovered; else the lit channel
    if (x < 0 || y < 0 || x >= kW || y >= kH || phong.image.at(x, y, 3) == 0.0f) return -1;
    int l = -1;
    for (int c = 0; c < 3; ++c)
      if (phong.image.at(x, y, c) > 0.0f) l = c;
    return l;
  };
  size_t predicted_fallback = 0, bleeding = 0, edge_pixels = 0;
  double worst_edge = 0.0, worst_mean = 0.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      for (int c = 0; c < 3; ++c)
        if (phong.image.at(x, y, c) == 0.0f && reduced.image.at(x, y, c) != 0.0f) ++bleeding;
      const int l = label(x, y);
      if ((x + y) % 2 == 0 || l < 0) continue;
      ASSERT_NE(l, -1);
      const bool horizontal = label(x - 1, y) == l && label(x + 1, y) == l;
      const bool vertical = label(x, y - 1) == l && label(x, y + 1) == l;
      for (int c = 0; c < 3; ++c) {
        const double got = reduced.image.at(x, y, c);
        if (!horizontal && !vertical) {
          worst_edge = std::max(worst_edge, rel(got, phong.image.at(x, y, c)));
          continue;
        }
        double sum = 0.0;
        if (horizontal) sum += 0.5 * (double(phong.image.at(x - 1, y, c)) + phong.image.at(x + 1, y, c));
        if (vertical) sum += 0.5 * (double(phong.image.at(x, y - 1, c)) + phong.image.at(x, y + 1, c));
        worst_mean = std::max(worst_mean, rel(got, sum / (int(horizontal) + int(vertical))));
      }
      if (!horizontal && !vertical) ++predicted_fallback;
      if (!horizontal || !vertical) ++edge_pixels;
    }
  std::printf("edge pixels %zu, lit themselves %zu (GPU %llu), max rel vs Phong there %.3g, vs the pair mean %.3g\n",
              edge_pixels, predicted_fallback, (unsigned long long)reduced.stats.reduced_fallback, worst_edge,
              worst_mean);
  EXPECT_EQ(bleeding, 0u);
  EXPECT_GT(predicted_fallback, 4u);  // the corners of every square at least
  EXPECT_EQ(reduced.stats.reduced_fallback, predicted_fallback);
  EXPECT_LE(worst_edge, kLatticeRel);
  EXPECT_LE(worst_mean, kMeanRel);
}

// With --aov the compute pass writes every layer the forward models write; the
// normal/depth layer is each pixel's own (the G-buffer's), so exactly Phong's.
// (That the interpolated terms sum to the beauty is LightingModelTest's
// every-model check.)
TEST_F(ReducedNormalsTest, AovNormalAndDepthLayerIsPhongs) {
  const PlaneSetup s = smooth_plane();
  Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("reduced") + "/aov.gltf"));
  const Frame phong = draw(scene, ShadingModel::Phong, s.width, s.height, true);
  const Frame reduced = draw(scene, ShadingModel::ReducedNormals, s.width, s.height, true);
  ASSERT_EQ(phong.image.channels, reduced.image.channels);
  const int nx = reduced.image.channel_index("normal.X");
  ASSERT_GE(nx, 0);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(reduced.image.at(x, y, nx + c), phong.image.at(x, y, nx + c)) << x << "," << y;
}

// A frame whose reduced-normals pass refuses its settings (here a lattice step
// below 2) has already made its descriptor pool and attachments: the error is
// clean and every object made so far is destroyed (the fixture's check, after
// the device is destroyed, reports any that leaked).
TEST_F(ReducedNormalsTest, ARefusedPassLeaksNothingOfItsFrame) {
  const PlaneSetup p = smooth_plane();
  Scene scene = load_gltf(write_plane_scene(p, make_temp_dir("reduced") + "/refused.gltf"));
  RenderSettings s;
  s.width = p.width;
  s.height = p.height;
  s.shading = ShadingModel::ReducedNormals;
  s.reduced_step = 1;
  try {
    renderer_->prepare(scene, s);
    ADD_FAILURE() << "step 1 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vkphong::test
