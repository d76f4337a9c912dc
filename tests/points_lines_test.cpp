// glTF's points and lines (modes 0-3) against closed forms under an
// orthographic camera (8 pixels per unit): vertices placed on pixel centres
// project exactly there, so a 1-pixel point covers exactly its pixel and a
// 1-pixel-wide axis-aligned line exactly the row (or column) of pixels between
// its ends. Without normals a point or line is its base colour x COLOR_0,
// exactly; with them it is lit (the fp64 reference, 1e-4 relative). The
// models that work on whole triangles draw them as Phong does, bit for bit.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "reference/lighting.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;
constexpr int kSize = 64;
constexpr double kMag = 4.0;
const glm::vec3 kBase(0.2f, 0.5f, 0.8f);

// The world point on z = 0 that projects to pixel coordinates (px, py) (y down).
glm::vec3 at_pixel(double px, double py) {
  return glm::vec3(float((px / kSize - 0.5) * 2 * kMag), float((0.5 - py / kSize) * 2 * kMag), 0.0f);
}

// One primitive of `mode` through `pixels` (pixel centres), pbr base colour
// kBase, optionally COLOR_0 and NORMAL (0, 0, 1) with a directional light.
std::string write_scene(const std::string& path, int mode, const std::vector<glm::ivec2>& pixels,
                        const std::vector<float>& colors = {}, bool normals = false) {
  GltfWriter w;
  TestMesh mesh;
  for (const glm::ivec2& p : pixels) {
    mesh.positions.push_back(at_pixel(p.x + 0.5, p.y + 0.5));
    if (normals) mesh.normals.push_back({0, 0, 1});
    mesh.indices.push_back(uint32_t(mesh.indices.size()));
  }
  const int material = w.add_material({{"pbrMetallicRoughness",
                                         {{"baseColorFactor", {kBase.x, kBase.y, kBase.z, 1.0}},
                                          {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}});
  const int m = w.add_mesh(mesh, material);
  w.json()["meshes"][size_t(m)]["primitives"][0]["mode"] = mode;
  if (!colors.empty()) w.json()["meshes"][size_t(m)]["primitives"][0]["attributes"]["COLOR_0"] = w.add_float_accessor(colors, 3);
  w.add_node({{"mesh", m}});
  const int light = w.add_light({{"type", "directional"}, {"color", {1.0, 1.0, 1.0}}, {"intensity", 2.0}});
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  w.json()["cameras"] = {{{"type", "orthographic"},
                          {"orthographic", {{"xmag", kMag}, {"ymag", kMag}, {"znear", 0.1}, {"zfar", 100.0}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
  return w.write(path);
}

std::set<std::pair<int, int>> covered(const Image& img) {
  std::set<std::pair<int, int>> out;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y, 3) > 0.5f) out.insert({x, y});
  return out;
}

// The pixels of the axis-aligned segment a-b, both ends excluded (a line's
// ends are where rasterisers may differ by a pixel).
std::set<std::pair<int, int>> inner_pixels(glm::ivec2 a, glm::ivec2 b) {
  std::set<std::pair<int, int>> out;
  const glm::ivec2 d = glm::sign(b - a);
  for (glm::ivec2 p = a + d; p != b; p += d) out.insert({p.x, p.y});
  return out;
}

class PointsLinesTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("points_lines");
  }
  Image render_file(const std::string& path, std::optional<ShadingModel> model = std::nullopt) {
    RenderSettings s;
    s.width = s.height = kSize;
    s.shading = model;
    return render(load_gltf(path), s).image;
  }
  // Every covered pixel is on some segment's pixels (ends included), and every
  // inner pixel of each segment is covered: nothing else is drawn.
  void expect_segments(const Image& img, const std::vector<std::pair<glm::ivec2, glm::ivec2>>& segments,
                       const std::string& what) {
    const auto got = covered(img);
    std::set<std::pair<int, int>> allowed;
    for (const auto& [a, b] : segments) {
      for (const auto& p : inner_pixels(a, b)) {
        EXPECT_TRUE(got.count(p)) << what << ": pixel (" << p.first << "," << p.second << ") of a segment is empty";
        allowed.insert(p);
      }
      allowed.insert({a.x, a.y});
      allowed.insert({b.x, b.y});
    }
    for (const auto& p : got)
      EXPECT_TRUE(allowed.count(p)) << what << ": pixel (" << p.first << "," << p.second << ") is off every segment";
  }
  std::string dir_;
};

const std::vector<glm::ivec2> kSquare = {{10, 12}, {40, 12}, {40, 44}, {10, 44}};

TEST_F(PointsLinesTest, LineModesDrawTheirSegmentsWhereTheyProject) {
  const auto seg = [](int i, int j) { return std::make_pair(kSquare[size_t(i)], kSquare[size_t(j)]); };
  expect_segments(render_file(write_scene(dir_ + "/lines.gltf", 1, kSquare)), {seg(0, 1), seg(2, 3)}, "LINES");
  expect_segments(render_file(write_scene(dir_ + "/loop.gltf", 2, kSquare)), {seg(0, 1), seg(1, 2), seg(2, 3), seg(3, 0)},
                  "LINE_LOOP");
  expect_segments(render_file(write_scene(dir_ + "/strip.gltf", 3, kSquare)), {seg(0, 1), seg(1, 2), seg(2, 3)},
                  "LINE_STRIP");
  const Scene loop = load_gltf(dir_ + "/loop.gltf");
  ASSERT_EQ(loop.primitives.size(), 1u);
  EXPECT_EQ(loop.primitives[0].topology, Topology::Lines);
  EXPECT_EQ(loop.count_of(Topology::Lines), 4u);
}

TEST_F(PointsLinesTest, PointsCoverTheirProjectedPixelWithBaseColourTimesColor0) {
  const std::vector<glm::ivec2> at = {{3, 5}, {20, 9}, {33, 33}, {60, 50}};
  const std::vector<float> colors = {1, 1, 1, 0.5f, 0.25f, 1, 0, 1, 0.5f, 0.75f, 0.75f, 0.75f};
  const Image img = render_file(write_scene(dir_ + "/points.gltf", 0, at, colors));
  const auto got = covered(img);
  EXPECT_EQ(got.size(), at.size());
  for (size_t i = 0; i < at.size(); ++i) {
    ASSERT_TRUE(got.count({at[i].x, at[i].y})) << "point " << i;
    for (int c = 0; c < 3; ++c)  // emission only: base colour x COLOR_0, exact in fp32
      EXPECT_EQ(img.at(at[i].x, at[i].y, c), kBase[c] * colors[3 * i + size_t(c)]) << "point " << i << " channel " << c;
  }
}

TEST_F(PointsLinesTest, LinesWithNormalsAreLit) {
  const Image img = render_file(write_scene(dir_ + "/lit.gltf", 1, {kSquare[0], kSquare[1]}, {}, true));
  const Scene scene = load_gltf(dir_ + "/lit.gltf");
  ASSERT_EQ(scene.primitives.size(), 1u);
  reference::SurfacePoint sp;
  sp.position = glm::dvec3(at_pixel(25.5, 12.5));
  sp.normal = {0, 0, 1};
  const glm::dvec3 want = reference::shade(scene.materials[scene.primitives[0].material], scene.lights, scene.ambient, sp,
                                           homogeneous_eye(scene.cameras.at(0))).total();  // orthographic: V = +Z
  ASSERT_GT(img.at(25, 12, 3), 0.5f);
  EXPECT_GT(want.x, 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(25, 12, c), want[c], 1e-4 * want[c] + 1e-6) << "channel " << c;
}

// Flat, hybrid, fast-phong and reduced-normals draw points and lines with
// Phong's pipeline: the same image, bit for bit; Gouraud draws its own.
TEST_F(PointsLinesTest, TriangleOnlyModelsDrawPointsAndLinesAsPhong) {
  for (int mode : {0, 1}) {
    const std::string path = write_scene(dir_ + "/m" + std::to_string(mode) + ".gltf", mode, kSquare, {}, true);
    const Image phong = render_file(path, ShadingModel::Phong);
    EXPECT_EQ(covered(phong).size() > 0, true);
    for (ShadingModel m : kAllShadingModels) {
      const Image img = render_file(path, m);
      if (m == ShadingModel::Gouraud) {
        EXPECT_EQ(covered(img), covered(phong)) << "mode " << mode;
        continue;
      }
      EXPECT_EQ(img.pixels, phong.pixels) << to_string(m) << ", mode " << mode;
    }
  }
}

}  // namespace
}  // namespace vkphong::test
