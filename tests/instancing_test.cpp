// EXT_mesh_gpu_instancing against closed forms, seen by an orthographic
// camera (8 pixels per unit, no perspective): a unit square covers exactly
// 8 x 8 pixel centres wherever it lies (its edges placed off the centres), so
// N non-overlapping instances cover exactly N x 64; each instance's covered
// pixels are centred on its projected TRANSLATION; a non-uniformly scaled
// instance of a tilted plane is lit with the inverse-transposed normal (the
// fp64 reference, 1e-4 relative as in render_closed_form_test). And one
// instanced draw equals the same placements written as separate nodes, for
// every shading model.
#include <cmath>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "reference/lighting.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;
constexpr int kSize = 64;
constexpr double kMag = 4.0;  // xmag = ymag: 8 pixels per unit

// Pixel coordinates (x right, y down from the top) of a world point on z = 0.
glm::dvec2 to_pixel(const glm::dvec3& p) { return {(p.x / kMag * 0.5 + 0.5) * kSize, (0.5 - p.y / kMag * 0.5) * kSize}; }

struct Placement {
  glm::dvec3 t{0.0};
  glm::dvec4 r{0, 0, 0, 1};  // quaternion x, y, z, w
  glm::dvec3 s{1.0};
};

void add_camera(GltfWriter& w) {
  w.json()["cameras"] = {{{"type", "orthographic"},
                          {"orthographic", {{"xmag", kMag}, {"ymag", kMag}, {"znear", 0.1}, {"zfar", 100.0}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
}

// A LAMBERT material under one directional light travelling -Z (L = +Z), no ambient.
int add_lambert_and_light(GltfWriter& w) {
  const int m = w.add_common_material("LAMBERT", glm::vec3(0.0f), glm::vec3(0.6f, 0.5f, 0.4f), glm::vec3(0.0f), 1.0);
  const int light = w.add_light({{"type", "directional"}, {"color", {1.0, 1.0, 1.0}}, {"intensity", 1.0}});
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  return m;
}

// The mesh under one node with the instances, or (separate) under a node each.
std::string write_scene(const std::string& path, const TestMesh& mesh, const std::vector<Placement>& placements,
                        bool separate = false) {
  GltfWriter w;
  const int mesh_index = w.add_mesh(mesh, add_lambert_and_light(w));
  add_camera(w);
  if (separate) {
    for (const Placement& p : placements)
      w.add_node({{"mesh", mesh_index}, {"translation", {p.t.x, p.t.y, p.t.z}},
                  {"rotation", {p.r.x, p.r.y, p.r.z, p.r.w}}, {"scale", {p.s.x, p.s.y, p.s.z}}});
    return w.write(path);
  }
  std::vector<float> t, r, s;
  for (const Placement& p : placements) {
    t.insert(t.end(), {float(p.t.x), float(p.t.y), float(p.t.z)});
    r.insert(r.end(), {float(p.r.x), float(p.r.y), float(p.r.z), float(p.r.w)});
    s.insert(s.end(), {float(p.s.x), float(p.s.y), float(p.s.z)});
  }
  const json attributes = {{"TRANSLATION", w.add_float_accessor(t, 3)}, {"ROTATION", w.add_float_accessor(r, 4)},
                           {"SCALE", w.add_float_accessor(s, 3)}};
  w.add_node({{"mesh", mesh_index}, {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}});
  w.json()["extensionsUsed"].push_back("EXT_mesh_gpu_instancing");
  return w.write(path);
}

struct Coverage {
  int count = 0;
  glm::dvec2 centroid{0.0};  // of the covered pixel centres
};
// Covered pixels (A > 0.5: one sample, so A is 0 or 1) inside the window of
// half size `radius` pixels around `centre` (radius 0: the whole image).
Coverage coverage(const Image& img, glm::dvec2 centre = {0, 0}, double radius = 0.0) {
  Coverage c;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      if (radius > 0.0 && (std::abs(p.x - centre.x) > radius || std::abs(p.y - centre.y) > radius)) continue;
      if (img.at(x, y, 3) <= 0.5f) continue;
      ++c.count;
      c.centroid += p;
    }
  if (c.count) c.centroid /= double(c.count);
  return c;
}

class InstancingTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("instancing");
  }
  Image render_file(const std::string& path, std::optional<ShadingModel> model = std::nullopt) {
    RenderSettings s;
    s.width = s.height = kSize;
    s.shading = model;
    return render(load_gltf(path), s).image;
  }
  std::string dir_;
};

// The unit square [-0.5, 0.5]^2 (8 x 8 pixels), translations off the pixel
// grid by 0.3 pixel so that no edge passes through a pixel centre.
const TestMesh kSquare = grid_plane(0.5f, 1);
// At least 2 units (16 pixels) apart, with the rotated rectangle of
// EachInstanceLiesAtItsTranslation at the origin: 9-pixel windows around
// each hold that instance alone.
const std::vector<Placement> kField = {{{-2.5 + 0.3 / 8, -2.5, 0}}, {{2.0, -2.5 + 0.3 / 8, 0}},
                                       {{-2.0, 2.0 + 0.3 / 8, 0}}, {{2.5 + 0.3 / 8, 2.5 + 0.3 / 8, 0}}};

TEST_F(InstancingTest, NInstancesCoverNTimesOneInstancesPixels) {
  const Image one = render_file(write_scene(dir_ + "/one.gltf", kSquare, {kField[0]}));
  const Image field = render_file(write_scene(dir_ + "/field.gltf", kSquare, kField));
  EXPECT_EQ(coverage(one).count, 64);
  EXPECT_EQ(coverage(field).count, int(kField.size()) * coverage(one).count);
  const Scene scene = load_gltf(dir_ + "/field.gltf");
  ASSERT_EQ(scene.primitives.size(), 1u) << "one primitive, drawn once with its instances";
  EXPECT_EQ(scene.primitives[0].instances.size(), kField.size());
  EXPECT_EQ(scene.triangle_count(), 2 * kField.size());
}

TEST_F(InstancingTest, EachInstanceLiesAtItsTranslation) {
  std::vector<Placement> field = kField;
  // Rotated a quarter turn about Z and scaled (2, 1, 1): a 1 x 2 upright rectangle, 8 x 16 pixels.
  field.push_back({{0.0 + 0.3 / 8, 0.0 + 0.3 / 8, 0}, {0, 0, std::sqrt(0.5), std::sqrt(0.5)}, {2, 1, 1}});
  const Image img = render_file(write_scene(dir_ + "/placed.gltf", kSquare, field));
  for (size_t i = 0; i < field.size(); ++i) {
    const glm::dvec2 want = to_pixel(field[i].t);
    const Coverage c = coverage(img, want, 9.0);
    EXPECT_EQ(c.count, i + 1 < field.size() ? 64 : 128) << "instance " << i;
    EXPECT_NEAR(c.centroid.x, want.x, 0.5) << "instance " << i;
    EXPECT_NEAR(c.centroid.y, want.y, 0.5) << "instance " << i;
  }
  const Coverage upright = coverage(img, to_pixel(field.back().t), 9.0);
  int rows = 0;  // the rectangle is 16 pixels tall: rotated, not merely scaled
  for (int y = 0; y < kSize; ++y) rows += img.at(int(to_pixel(field.back().t).x), y, 3) > 0.5f;
  EXPECT_EQ(rows, 16) << upright.count;
}

// A plane tilted 45 degrees about Y (z = x, unit normal (-1, 0, 1)/sqrt 2),
// instanced with scale (2, 1, 1): its surface is z = x/2, whose normal is the
// inverse transpose's (-1/2, 0, 1), not the matrix's (-2, 0, 1).
TEST_F(InstancingTest, NonUniformScaleLightsWithTheInverseTransposedNormal) {
  TestMesh tilted = grid_plane(0.5f, 2);
  for (glm::vec3& p : tilted.positions) p.z = p.x;
  for (glm::vec3& n : tilted.normals) n = glm::normalize(glm::vec3(-1, 0, 1));
  const Image img = render_file(write_scene(dir_ + "/tilted.gltf", tilted, {{{0.3 / 8, 0.3 / 8, 0}, {0, 0, 0, 1}, {2, 1, 1}}}));
  Material m;
  m.diffuse = {0.6, 0.5, 0.4};
  m.specular_model = SpecularModel::None;
  Light sun;
  sun.type = LightType::Directional;
  sun.direction = {0, 0, -1};
  reference::SurfacePoint sp;
  sp.normal = glm::normalize(glm::dvec3(-0.5, 0, 1));
  const glm::dvec3 want = reference::shade(m, {sun}, glm::dvec3(0.0), sp, glm::dvec3(0, 0, 5)).total();
  const int x = kSize / 2, y = kSize / 2;
  ASSERT_GT(img.at(x, y, 3), 0.5f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(x, y, c), want[c], 1e-4 * want[c]) << "channel " << c;
}

// Every model's vertex stage places the instances as the node transforms
// would: the images agree but for fp32 rounding (the GPU multiplies the
// instance matrix, the loader baked the node's in double): at most a few
// edge pixels may flip coverage, and lit values agree to 1e-4.
TEST_F(InstancingTest, OneInstancedDrawEqualsSeparateNodesInEveryModel) {
  std::vector<Placement> field = kField;
  field.push_back({{0.0, 0.2, 0.5}, {0.2, 0.3, 0.1, 0.927}, {1.5, 0.7, 1.2}});
  const TestMesh mesh = grid_plane(0.5f, 3);
  const std::string inst = write_scene(dir_ + "/inst.gltf", mesh, field);
  const std::string sep = write_scene(dir_ + "/sep.gltf", mesh, field, true);
  for (ShadingModel model : kAllShadingModels) {
    const Image a = render_file(inst, model), b = render_file(sep, model);
    int coverage_flips = 0, compared = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const bool ca = a.at(x, y, 3) > 0.5f, cb = b.at(x, y, 3) > 0.5f;
        if (ca != cb) ++coverage_flips;
        if (!ca || !cb) continue;
        ++compared;
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(a.at(x, y, c), b.at(x, y, c), 1e-4 * std::max(1.0f, b.at(x, y, c)))
              << to_string(model) << " pixel (" << x << "," << y << ") channel " << c;
      }
    EXPECT_LE(coverage_flips, 4) << to_string(model);
    EXPECT_GT(compared, 300) << to_string(model);
  }
}

}  // namespace
}  // namespace vkphong::test
