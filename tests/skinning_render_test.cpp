// Skinning on the GPU, in the vertex stage of every shading model, against the
// CPU reference (renderer/reference/skinning.h) and closed forms. A strip along
// +X from 0 to 2 (half width 0.25) is skinned to two joints: joint 0 at the
// origin, joint 1 at x = 1 (its child); vertices with x < 1 follow joint 0,
// x > 1 joint 1, x = 1 both (weights 0.3 and 0.3, which the loader normalises
// to 0.5 each). Seen by an orthographic camera on +Z, 3 world units across 48
// pixels: every straight edge of the strip falls on a pixel edge.
// - Joint 1 turned 90 degrees about +Z: the strip bends up at the joint; the
//   pixels the GPU covers are those whose centres lie in the reference's
//   skinned triangles (pixels whose centre lies within 1e-4 of an edge of the
//   slanted joint triangles are not judged: rasterisation rules decide them).
// - Joint 1 turned 60 degrees about +Y (the far half tilts away from the
//   light along -Z): a LAMBERT kd = 0.8 is lit 0.8 on the near half and
//   0.8 cos 60 = 0.4 on the far half, whose vertex normals and faces are all
//   turned: so flat's skinned triangle, Gouraud's skinned vertex and the
//   per-fragment models' interpolated normal all give exactly that.
// The host's posed vertices are put back to the bind pose before drawing, so
// only the GPU's skinning can bend the strip (and the render area, which the
// host's vertices bound, is the whole image).
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "reference/skinning.h"
#include "scene/gltf_loader.h"

namespace vkphong {
namespace {

using nlohmann::json;
constexpr int kSize = 48;
constexpr double kHalfView = 1.5;             // xmag = ymag
const glm::dvec2 kViewCenter(1.0, 0.5);       // the camera's x, y
constexpr float kHalfWidth = 0.25f;

// The strip with joint 1's rotation `q` (x, y, z, w), lit by a directional light along -Z.
std::string skinned_strip(const std::vector<double>& q, const std::string& name) {
  test::GltfWriter w;
  test::TestMesh m;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  for (int i = 0; i <= 4; ++i)
    for (float y : {-kHalfWidth, kHalfWidth}) {
      m.positions.push_back({0.5f * float(i), y, 0});
      m.normals.push_back({0, 0, 1});
      joints.insert(joints.end(), {0, 1, 0, 0});
      if (i < 2) weights.insert(weights.end(), {1, 0, 0, 0});
      else if (i == 2) weights.insert(weights.end(), {0.3f, 0.3f, 0, 0});  // normalised to 0.5, 0.5
      else weights.insert(weights.end(), {0, 1, 0, 0});
    }
  for (uint32_t i = 0; i < 4; ++i) m.indices.insert(m.indices.end(), {2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1});
  const int mesh = w.add_mesh(m, w.add_common_material("LAMBERT", {0, 0, 0}, {0.8f, 0.8f, 0.8f}, {0, 0, 0}, 1));
  auto& prim = w.json()["meshes"][mesh]["primitives"][0];
  prim["attributes"]["JOINTS_0"] = w.add_joints_accessor(joints);
  prim["attributes"]["WEIGHTS_0"] = w.add_float_accessor(weights, "VEC4");
  const int j1 = w.add_child_node({{"translation", {1, 0, 0}}, {"rotation", q}});
  const int j0 = w.add_node({{"children", json::array({j1})}});
  w.add_node({{"mesh", mesh}, {"skin", 0}, {"translation", {10, 10, 10}}});  // ignored for a skinned mesh
  json skin;
  skin["joints"] = json::array({j0, j1});
  skin["inverseBindMatrices"] = w.add_float_accessor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,    // at the origin
                                                      1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1},  // bound at x = 1
                                                     "MAT4");
  w.json()["skins"] = json::array({skin});
  const int light = w.add_light({{"type", "directional"}, {"intensity", 1.0}});  // along the node's -Z
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  w.json()["cameras"] = json::array({{{"type", "orthographic"},
                                      {"orthographic", {{"xmag", kHalfView}, {"ymag", kHalfView}, {"znear", 0.1}, {"zfar", 100}}}}});
  w.add_node({{"camera", 0}, {"translation", {kViewCenter.x, kViewCenter.y, 10}}});
  return w.write(test::make_temp_dir("skinning_render") + "/" + name);
}

glm::dvec2 pixel_center(int x, int y) {
  return kViewCenter + glm::dvec2((x + 0.5) / kSize * 2 - 1, 1 - (y + 0.5) / kSize * 2) * kHalfView;
}

// Signed distance of `p` from the edge a -> b (positive on its left).
double edge_distance(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  const glm::dvec2 e = b - a;
  return (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / glm::length(e);
}

// 1: inside one of the reference's triangles, 0: outside all, -1: within 1e-4 of an edge (not judged).
int reference_coverage(const Primitive& p, const reference::SkinnedVertices& v, const glm::dvec2& c) {
  bool near = false;
  for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const glm::dvec2 a(v.positions[p.indices[t]]), b(v.positions[p.indices[t + 1]]), d(v.positions[p.indices[t + 2]]);
    const double e0 = edge_distance(a, b, c), e1 = edge_distance(b, d, c), e2 = edge_distance(d, a, c);
    if (e0 > 1e-4 && e1 > 1e-4 && e2 > 1e-4) return 1;
    if (e0 > -1e-4 && e1 > -1e-4 && e2 > -1e-4) near = true;
  }
  return near ? -1 : 0;
}

class SkinningRenderTest : public test::DeviceTest {
 protected:
  // The file's pose at t = 0 with the host's skinned vertices put back to the
  // bind pose; drawn with `model`.
  Image render_bind_posed(const Scene& posed, ShadingModel model) {
    Scene scene = posed;
    Primitive& p = scene.primitives.at(0);
    for (size_t i = 0; i < p.positions.size(); ++i) {
      p.positions[i] = p.skin->positions[i];
      p.normals[i] = p.skin->normals[i];
    }
    RenderSettings s;
    s.width = s.height = kSize;
    s.shading = model;
    // The render area is the host's vertices' bounds (here the bind pose's): the whole image instead.
    s.bounded_render_area = false;
    resolve_lighting(scene, s, nullptr);
    return render(scene, s).image;
  }
};

TEST_F(SkinningRenderTest, StripBendsAtTheJointAsTheReferenceSkinsItInEveryModel) {
  const double h = std::sqrt(0.5);
  const Scene scene = load_gltf(skinned_strip({0, 0, h, h}, "bend.gltf"));
  ASSERT_EQ(scene.primitives.size(), 1u);
  const Primitive& p = scene.primitives[0];
  ASSERT_TRUE(p.skin);
  const reference::SkinnedVertices v = reference::skin_vertices(scene, p);
  // The closed form: joint 1 maps (x, y) to (1 - y, x - 1); the tip's corners reach y = 1.
  EXPECT_NEAR(glm::distance(v.positions.back(), glm::dvec3(1.0 - kHalfWidth, 1.0, 0.0)), 0.0, 1e-6);
  for (const ShadingModel model : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid,
                                   ShadingModel::FastPhong, ShadingModel::ReducedNormals}) {
    const Image image = render_bind_posed(scene, model);
    const int a = image.channel_index("A");
    int judged = 0, wrong = 0, covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const int expected = reference_coverage(p, v, pixel_center(x, y));
        if (expected < 0) continue;
        ++judged;
        const bool drawn = image.at(x, y, a) > 0.5f;
        covered += drawn;
        if (drawn != (expected == 1)) ++wrong;
      }
    EXPECT_EQ(wrong, 0) << to_string(model) << ": " << judged << " pixels judged";
    // Bent: the upright half's pixels (8 x 16 of them) are drawn, the unbent far half's are not.
    EXPECT_GT(covered, 8 * 16) << to_string(model);
    const auto at = [&](double wx, double wy) {
      return image.at(int((wx - kViewCenter.x + kHalfView) / (2 * kHalfView) * kSize),
                      int((kViewCenter.y + kHalfView - wy) / (2 * kHalfView) * kSize), a);
    };
    EXPECT_GT(at(1.0, 0.8), 0.5f) << to_string(model) << ": the upright half";
    EXPECT_LT(at(1.8, 0.0), 0.5f) << to_string(model) << ": where the unbent strip would be";
  }
}

TEST_F(SkinningRenderTest, TiltedHalfIsLitByItsSkinnedNormalInEveryModel) {
  const double half = 30.0 * 3.14159265358979323846 / 180.0;  // 60 degrees about +Y
  const Scene scene = load_gltf(skinned_strip({0, std::sin(half), 0, std::cos(half)}, "tilt.gltf"));
  const reference::SkinnedVertices v = reference::skin_vertices(scene, scene.primitives.at(0));
  // The reference's far normals: (sin 60, 0, cos 60).
  EXPECT_NEAR(glm::distance(v.normals.back(), glm::dvec3(std::sqrt(0.75), 0.0, 0.5)), 0.0, 1e-6);
  for (const ShadingModel model : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Hybrid,
                                   ShadingModel::FastPhong, ShadingModel::ReducedNormals}) {
    const Image image = render_bind_posed(scene, model);
    const int r = image.channel_index("R");
    // Pixels inside the first segment (x in [0, 0.5]) and the last, whose
    // projection is x in [1.25, 1.5] (1 + (x - 1) cos 60), |y| < 0.25, more than
    // a pixel from their ends: reduced-normals' off-lattice pixels are the mean of
    // neighbours a pixel away, which must lie in the same segment.
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec2 c = pixel_center(x, y);
        if (std::abs(c.y) > 0.2) continue;
        const bool near = c.x > 0.07 && c.x < 0.43, far = c.x > 1.32 && c.x < 1.43;
        if (!near && !far) continue;
        // One directional term in fp32 (the normal skinned, normalised): 1e-6
        // (measured 7e-8); a normal 7 degrees off changes it by 0.08.
        EXPECT_NEAR(image.at(x, y, r), near ? 0.8 : 0.4, 1e-6) << to_string(model) << " at (" << c.x << ", " << c.y << ")";
      }
  }
}

}  // namespace
}  // namespace vkphong
