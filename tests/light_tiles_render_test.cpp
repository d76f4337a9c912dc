// Phong with per-tile light lists (frame/light_tiles.h, shaders/tiled_lights.glsl)
// against the fp64 reference, on scenes of 1 to 256 lights of every type
// (directional, point with 1/d^2, a range or a custom law, smooth and Warn
// spots): with an error bound E, every pixel and channel is within E of the
// reference plus fp32's 1e-4 relative (render_closed_form_test.cpp's
// tolerance, floor 1e-3); with culling off, within fp32's tolerance alone; at
// or below the baked light count the lists do not apply and the image is the
// same bit for bit whatever E.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

PlaneSetup tiled_light_scene(int n) {
  PlaneSetup s;
  s.width = 96;
  s.height = 64;
  s.material = common_material("PHONG", {0.1f, 0.1f, 0.1f}, {0.6f, 0.5f, 0.4f}, {0.4f, 0.4f, 0.4f}, 30.0,
                               {{"specularWeight", "schlick"}});
  s.ambient = {0.05, 0.05, 0.05};
  std::mt19937 rng{uint32_t(n)};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const json node = {{"translation", {1.1 * u(rng), 1.1 * u(rng), 0.15 + 0.3 * (u(rng) + 1.0)}}};
    const double k = 4.0 / std::max(n, 4);
    json spot = {{"type", "spot"}, {"color", {1.0, 0.8, 0.6}}, {"intensity", 2.0 * k},
                 {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.4}}}};
    switch (i % 5) {
      case 0: s.lights.push_back({{{"type", "point"}, {"intensity", k}, {"range", 0.5}}, node}); break;
      case 1: s.lights.push_back({{{"type", "point"}, {"intensity", k}, {"extras", {{"attenuation", {1.0, 2.0, 8.0}}}}}, node}); break;
      case 2: s.lights.push_back({spot, node}); break;
      case 3:
        spot["extras"] = {{"spotExponent", 4.0}};
        s.lights.push_back({spot, node});
        break;
      default: s.lights.push_back({{{"type", "directional"}, {"intensity", 0.1 * k}}, {}}); break;
    }
  }
  return s;
}

class LightTilesRenderTest : public DeviceTest {
 protected:
  Image render_with(const PlaneSetup& s, double error, Scene* loaded) {
    Scene scene = load_gltf(write_plane_scene(s, make_temp_dir("light_tiles") + "/plane.gltf"));
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.shading = ShadingModel::Phong;
    settings.light_cull_error = error;
    Image image = render(scene, settings).image;
    *loaded = std::move(scene);
    return image;
  }
  // The largest excess of |image - reference| over allowed + 1e-4 max(|reference|, 1e-3), over pixels and channels.
  static double excess(const Image& img, const std::vector<PixelReference>& refs, double allowed) {
    double worst = -INFINITY;
    for (const PixelReference& r : refs)
      for (int c = 0; c < 3; ++c) {
        const double want = r.terms.total()[c];
        worst = std::max(worst, std::abs(img.at(r.x, r.y, c) - want) - allowed - 1e-4 * std::max(std::abs(want), 1e-3));
      }
    return worst;
  }
};

// The largest |a - b| of the beauty's R, G, B over the reference's pixels.
double largest_tile_difference(const Image& a, const Image& b, const std::vector<PixelReference>& refs) {
  double d = 0.0;
  for (const PixelReference& r : refs)
    for (int c = 0; c < 3; ++c) d = std::max(d, double(std::abs(a.at(r.x, r.y, c) - b.at(r.x, r.y, c))));
  return d;
}

TEST_F(LightTilesRenderTest, WithinTheBoundOfTheReference) {
  double lossy = 0.0;
  for (int n : {5, 16, 64, 256}) {
    const PlaneSetup s = tiled_light_scene(n);
    Scene scene;
    const Image exact = render_with(s, -1.0, &scene);
    ASSERT_EQ(scene.lights.size(), size_t(n));
    const std::vector<PixelReference> refs = phong_reference(scene, s);
    ASSERT_GT(refs.size(), size_t(s.width * s.height / 4));
    EXPECT_LE(excess(exact, refs, 0.0), 0.0) << n << " lights, every light kept";
    // 2^-12 drops lights that cannot reach a tile (range, cone) and skips highlights within
    // their share; 0.05 also drops lights that can, each bounded by 0.05 / (point + spot lights).
    for (double bound : {1.0 / 4096.0, 0.05}) {
      const Image culled = render_with(s, bound, &scene);
      EXPECT_LE(excess(culled, refs, bound), 0.0) << n << " lights, culled to within " << bound;
      const double differ = largest_tile_difference(culled, exact, refs);
      EXPECT_LE(differ, bound * (1.0 + 1e-3)) << n << " lights";
      if (bound > 0.01) lossy = std::max(lossy, differ);
      std::printf("%d lights, bound %.3g: largest difference to every light kept %.3g\n", n, bound, differ);
    }
    // Dropping every positional light (a bound no light exceeds) shows the lists are in use.
    const Image none = render_with(s, 1e30, &scene);
    EXPECT_GT(largest_tile_difference(none, exact, refs), 0.01) << n << " lights: the tiles' lists were not used";
  }
  EXPECT_GT(lossy, 0.0) << "no scene dropped a light that reaches its tile: the bound was not exercised";
}

TEST_F(LightTilesRenderTest, AtTheBakedCountNothingChanges) {
  for (int n : {1, 4}) {
    const PlaneSetup s = tiled_light_scene(n);
    Scene scene;
    const Image a = render_with(s, 1.0, &scene), b = render_with(s, -1.0, &scene);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_TRUE(std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin())) << n << " lights";
  }
}

}  // namespace
}  // namespace vkphong::test
