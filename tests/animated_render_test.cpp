// Posed scenes drawn on the device against closed forms (orthographic camera,
// 4 pixels per world unit, so a pixel is 0.25): a square translating LINEARly
// covers pixels whose centroid is where the interpolation puts it at t; a bar
// rotating from 0 to 90 degrees is drawn at 45 halfway. Also: the frames of a
// sequence drawn by one FrameRenderer build no pipeline after the first and
// keep the first frame's textures.
#include <cmath>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "scene/gltf_loader.h"

namespace vkphong {
namespace {

using nlohmann::json;
constexpr int kSize = 64;
constexpr double kHalf = 8.0;  // world half extent of the view

// The coverage-weighted centroid of what is drawn, in world units.
glm::dvec2 coverage_centroid(const Image& image) {
  const int a = image.channel_index("A");
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.at(x, y, a);
      sx += w * ((x + 0.5) / image.width * 2 * kHalf - kHalf);
      sy += w * (kHalf - (y + 0.5) / image.height * 2 * kHalf);
      n += w;
    }
  return n > 0 ? glm::dvec2(sx / n, sy / n) : glm::dvec2(NAN);
}

// `mesh` on node 0, driven by one channel (path, keys at 0 and 2 s, `values`),
// seen by an orthographic camera on +Z.
std::string animated_file(const test::TestMesh& mesh, const std::string& path, const std::vector<float>& values,
                          const char* type, const std::string& name) {
  test::GltfWriter w;
  const int m = w.add_mesh(mesh, w.add_common_material("CONSTANT", {1, 1, 1}, {}, {}, 1));
  w.add_node({{"mesh", m}});
  w.json()["cameras"] = json::array({{{"type", "orthographic"},
                                      {"orthographic", {{"xmag", kHalf}, {"ymag", kHalf}, {"znear", 0.1}, {"zfar", 100}}}}});
  w.add_node({{"camera", 0}, {"translation", {0, 0, 10}}});
  json channel = {{"sampler", 0}, {"target", {{"node", 0}, {"path", path}}}};
  json sampler = {{"input", w.add_float_accessor({0, 2}, "SCALAR")}, {"output", w.add_float_accessor(values, type)}};
  json animation;
  animation["channels"] = json::array({channel});
  animation["samplers"] = json::array({sampler});
  w.json()["animations"] = json::array({animation});
  return w.write(test::make_temp_dir("anim_render") + "/" + name);
}

class AnimatedRenderTest : public test::DeviceTest {
 protected:
  Image render_at(const std::string& file, double t) {
    LoadOptions o;
    o.time = t;
    Scene scene = load_gltf(file, o);
    RenderSettings s;
    s.width = s.height = kSize;
    resolve_lighting(scene, s, nullptr);
    return render(scene, s).image;
  }
};

TEST_F(AnimatedRenderTest, TranslatingSquareIsDrawnWhereTheInterpolationPutsIt) {
  // A 2 x 2 square from (-4, 0) at t = 0 to (4, 2) at t = 2; its edges fall on
  // pixel edges at the times below, so the coverage centroid is exact up to
  // rasterisation rules: 0.05 world units (a fifth of a pixel).
  const std::string f = animated_file(test::grid_plane(1.0f, 1), "translation", {-4, 0, 0, 4, 2, 0}, "VEC3", "move.gltf");
  for (double t : {0.0, 0.5, 1.5, 3.0}) {
    const double u = std::min(t / 2.0, 1.0);
    const glm::dvec2 c = coverage_centroid(render_at(f, t));
    EXPECT_NEAR(c.x, -4.0 + 8.0 * u, 0.05) << "t = " << t;
    EXPECT_NEAR(c.y, 2.0 * u, 0.05) << "t = " << t;
  }
}

TEST_F(AnimatedRenderTest, RotationHalfwayIsDrawnAtHalfTheAngle) {
  // A bar from x = 1 to 7 (0.5 wide) about the origin, turned 0 to 90 degrees
  // about +Z over 2 s: at t = 1 its centroid lies at 45 degrees. The bar's
  // pixel staircase moves the centroid by well under a pixel (0.25) at radius
  // 4: 1 degree.
  test::TestMesh bar;
  bar.positions = {{1, -0.25f, 0}, {7, -0.25f, 0}, {7, 0.25f, 0}, {1, 0.25f, 0}};
  bar.indices = {0, 1, 2, 0, 2, 3};
  const float h = float(std::sqrt(0.5));
  const std::string f = animated_file(bar, "rotation", {0, 0, 0, 1, 0, 0, h, h}, "VEC4", "turn.gltf");
  for (double t : {0.0, 1.0, 2.0}) {
    const glm::dvec2 c = coverage_centroid(render_at(f, t));
    EXPECT_NEAR(std::atan2(c.y, c.x) * 180.0 / 3.14159265358979323846, 45.0 * t, 1.0) << "t = " << t;
    EXPECT_NEAR(glm::length(c), 4.0, 0.1) << "t = " << t;
  }
}

TEST_F(AnimatedRenderTest, LaterFramesOfASequenceBuildNoPipeline) {
  const std::string f = animated_file(test::grid_plane(1.0f, 1), "translation", {-4, 0, 0, 4, 2, 0}, "VEC3", "seq.gltf");
  const GltfSource source(f);
  RenderSettings s;
  s.width = s.height = kSize;
  int after_first = 0;
  for (int i = 0; i < 3; ++i) {
    Scene scene = source.scene_at({}, 0.5 * i);
    resolve_lighting(scene, s, nullptr);
    const RenderResult r = render(scene, s);
    if (i == 0) after_first = r.pipelines_created;
    EXPECT_EQ(r.pipelines_created, after_first) << "frame " << i;
    EXPECT_NEAR(coverage_centroid(r.image).x, -4.0 + 2.0 * i, 0.05) << "frame " << i;
  }
}

// A sequence's frames (one GltfSource) share the textures the first uploaded;
// another file's scene uploads its own.
TEST_F(AnimatedRenderTest, LaterFramesOfASequenceKeepTheTexturesOnTheDevice) {
  const std::string f = animated_file(test::grid_plane(1.0f, 1), "translation", {-4, 0, 0, 4, 2, 0}, "VEC3", "keep.gltf");
  const GltfSource source(f);
  RenderSettings s;
  s.width = s.height = kSize;
  Scene first = source.scene_at({}, 0.0), second = source.scene_at({}, 1.0);
  resolve_lighting(first, s, nullptr);
  resolve_lighting(second, s, nullptr);
  const auto a = renderer_->prepare(first, s);
  const auto b = renderer_->prepare(second, s);
  EXPECT_EQ(a->textures(), b->textures());
  Scene other = load_gltf(f);
  resolve_lighting(other, s, nullptr);
  EXPECT_NE(renderer_->prepare(other, s)->textures(), b->textures());
}

}  // namespace
}  // namespace vkphong
