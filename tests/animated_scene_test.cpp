// Posed scenes against closed forms, through the loader a user's file goes
// through: a LINEAR translation puts the geometry where the interpolation says
// at t, STEP holds the left key, CUBICSPLINE is the Hermite value, a rotation
// halfway is half the angle; morph weights 0.5 move vertices halfway; a strip
// skinned to two joints bends at the joint (the mesh node's own transform not
// applied, weights normalised); malformed channels warn by name and animate nothing.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gltf_writer.h"
#include "reference/skinning.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong {
namespace {

using test::GltfWriter;
using nlohmann::json;

// float geometry (the Scene's) from double arithmetic on exact inputs: 1e-5 covers fp32 rounding of values near 1..4.
constexpr double kTol = 1e-5;

glm::dvec3 centroid(const Scene& s) {
  glm::dvec3 c(0.0);
  size_t n = 0;
  for (const Primitive& p : s.primitives)
    for (const glm::vec3& v : p.positions) c += glm::dvec3(v), ++n;
  return n ? c / double(n) : c;
}

// "animations": one animation with one channel driving nodes[node].path by (in, out).
json one_channel(int node, const std::string& path, int in, int out, const std::string& interpolation = "LINEAR") {
  json channel = {{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}};
  json sampler = {{"input", in}, {"output", out}, {"interpolation", interpolation}};
  json animation;
  animation["channels"] = json::array({channel});
  animation["samplers"] = json::array({sampler});
  return json::array({animation});
}

Scene load_at(const std::string& path, double t, const std::string& animation = "") {
  LoadOptions o;
  o.time = t;
  if (!animation.empty()) o.animation = parse_animation_choice(animation);
  return load_gltf(path, o);
}

// A unit square (centroid at the origin) on one node, its translation driven
// by one channel with `interpolation`, keys `times`, outputs `values` (VEC3s).
std::string translated_square(const std::string& interpolation, const std::vector<float>& times,
                              const std::vector<float>& values) {
  GltfWriter w;
  const int mesh = w.add_mesh(test::grid_plane(0.5f, 1), w.add_common_material("LAMBERT", {}, {1, 1, 1}, {}, 1));
  const int node = w.add_node({{"mesh", mesh}});
  const int in = w.add_float_accessor(times, "SCALAR"), out = w.add_float_accessor(values, "VEC3");
  w.json()["animations"] = one_channel(node, "translation", in, out, interpolation);
  return w.write(test::make_temp_dir("anim") + "/square.gltf");
}

TEST(AnimatedScene, LinearTranslationPlacesTheCentroid) {
  const std::string f = translated_square("LINEAR", {0, 2}, {0, 0, 0, 4, 2, 0});
  for (double t : {-1.0, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0}) {
    const double u = std::clamp(t / 2.0, 0.0, 1.0);
    const glm::dvec3 c = centroid(load_at(f, t));
    EXPECT_NEAR(c.x, 4.0 * u, kTol) << "t = " << t;
    EXPECT_NEAR(c.y, 2.0 * u, kTol) << "t = " << t;
  }
  EXPECT_NEAR(centroid(load_at(f, 1.0, "none")).x, 0.0, kTol);  // the rest pose
}

TEST(AnimatedScene, StepHoldsTheLeftKey) {
  const std::string f = translated_square("STEP", {0, 1, 2}, {0, 0, 0, 1, 0, 0, 3, 0, 0});
  EXPECT_NEAR(centroid(load_at(f, 0.99)).x, 0.0, kTol);
  EXPECT_NEAR(centroid(load_at(f, 1.0)).x, 1.0, kTol);
  EXPECT_NEAR(centroid(load_at(f, 1.99)).x, 1.0, kTol);
  EXPECT_NEAR(centroid(load_at(f, 2.5)).x, 3.0, kTol);
}

TEST(AnimatedScene, CubicSplineTranslationIsTheHermiteValue) {
  // Keys at 0 and 2 (dt = 2): x from 0 (out-tangent 3) to 1 (in-tangent -1).
  const std::string f = translated_square("CUBICSPLINE", {0, 2}, {0, 0, 0, 0, 0, 0, 3, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0});
  const double u = 0.25, dt = 2.0;
  const double x = (u * u * u - 2 * u * u + u) * dt * 3 + (-2 * u * u * u + 3 * u * u) * 1 + (u * u * u - u * u) * dt * -1;
  EXPECT_NEAR(centroid(load_at(f, 0.5)).x, x, kTol);
}

TEST(AnimatedScene, RotationHalfwayIsHalfTheAngle) {
  GltfWriter w;
  test::TestMesh m;  // one triangle with a vertex at (1, 0, 0)
  m.positions = {{1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  m.indices = {0, 1, 2};
  const int mesh = w.add_mesh(m, -1);
  w.add_node({{"mesh", mesh}});
  const float h = float(std::sqrt(0.5));
  const int in = w.add_float_accessor({0, 1}, "SCALAR"), out = w.add_float_accessor({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  w.json()["animations"] = one_channel(0, "rotation", in, out);
  const std::string f = w.write(test::make_temp_dir("anim") + "/rot.gltf");
  const glm::vec3 v = load_at(f, 0.5).primitives.at(0).positions[0];
  EXPECT_NEAR(std::atan2(v.y, v.x), 3.14159265358979323846 / 4, kTol);  // 45 of 90 degrees
  EXPECT_NEAR(glm::length(v), 1.0, kTol);
}

// A square with one morph target moving every vertex by (0, 0, 2).
GltfWriter morphing_square(int& node) {
  GltfWriter w;
  const int mesh = w.add_mesh(test::grid_plane(0.5f, 1), -1);
  const int delta = w.add_float_accessor({0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 0, 2}, "VEC3");
  json target;
  target["POSITION"] = delta;
  w.json()["meshes"][mesh]["primitives"][0]["targets"] = json::array({target});
  w.json()["meshes"][mesh]["weights"] = json::array({0.25});
  node = w.add_node({{"mesh", mesh}, {"weights", json::array({0.5})}});
  return w;
}

TEST(AnimatedScene, MorphTargetAtHalfWeightMovesHalfway) {
  int node = 0;
  GltfWriter w = morphing_square(node);
  const std::string f = w.write(test::make_temp_dir("anim") + "/morph.gltf");
  const Scene s = load_gltf(f);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.at(0);
  for (const glm::vec3& v : s.primitives.at(0).positions) EXPECT_NEAR(v.z, 1.0, kTol);  // the node's 0.5, not the mesh's 0.25
}

TEST(AnimatedScene, AnimatedMorphWeights) {
  int node = 0;
  GltfWriter w = morphing_square(node);
  const int in = w.add_float_accessor({0, 1}, "SCALAR"), out = w.add_float_accessor({0, 1}, "SCALAR");
  w.json()["animations"] = one_channel(node, "weights", in, out);
  const std::string f = w.write(test::make_temp_dir("anim") + "/morph_anim.gltf");
  EXPECT_NEAR(centroid(load_at(f, 0.25)).z, 0.5, kTol);
  EXPECT_NEAR(centroid(load_at(f, 1.0)).z, 2.0, kTol);
}

// A strip along +X from 0 to 2 at y = +-0.1: vertices with x < 1 follow joint
// 0 (at the origin), x > 1 joint 1 (at x = 1, a child of joint 0), x = 1 both
// (weights 0.3 and 0.3: normalised to 0.5 each). Joint 1 turns 90 degrees about +Z.
// `edit` changes the JSON before it is written (the hostile variants).
std::string bent_strip(const std::function<void(json&)>& edit) {
  GltfWriter w;
  test::TestMesh m;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  for (int i = 0; i <= 4; ++i)
    for (float y : {-0.1f, 0.1f}) {
      const float x = 0.5f * float(i);
      m.positions.push_back({x, y, 0});
      m.normals.push_back({0, 0, 1});
      joints.insert(joints.end(), {0, 1, 0, 0});
      if (i < 2) weights.insert(weights.end(), {1, 0, 0, 0});
      else if (i == 2) weights.insert(weights.end(), {0.3f, 0.3f, 0, 0});
      else weights.insert(weights.end(), {0, 1, 0, 0});
    }
  for (uint32_t i = 0; i < 4; ++i) m.indices.insert(m.indices.end(), {2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1});
  const int mesh = w.add_mesh(m, -1);
  auto& prim = w.json()["meshes"][mesh]["primitives"][0];
  prim["attributes"]["JOINTS_0"] = w.add_joints_accessor(joints);
  prim["attributes"]["WEIGHTS_0"] = w.add_float_accessor(weights, "VEC4");
  const float h = float(std::sqrt(0.5));
  const int j1 = w.add_child_node({{"translation", {1, 0, 0}}, {"rotation", {0, 0, h, h}}});
  const int j0 = w.add_node({{"children", json::array({j1})}});
  // The skinned mesh's node is moved far away: glTF ignores that transform.
  w.add_node({{"mesh", mesh}, {"skin", 0}, {"translation", {10, 10, 10}}});
  const int ibm = w.add_float_accessor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,    // joint 0: at the origin
                                        1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1},  // joint 1: bound at x = 1
                                       "MAT4");
  json skin;
  skin["joints"] = json::array({j0, j1});
  skin["inverseBindMatrices"] = ibm;
  w.json()["skins"] = json::array({skin});
  edit(w.json());
  return w.write(test::make_temp_dir("anim") + "/strip.gltf");
}

std::string bent_strip() { return bent_strip([](json&) {}); }

TEST(AnimatedScene, StripSkinnedToTwoJointsBendsAtTheJoint) {
  const Scene s = load_gltf(bent_strip());
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.at(0);
  const Primitive& p = s.primitives[0];
  for (size_t k = 0; k < p.positions.size(); ++k) {
    const int i = int(k / 2);
    const double x = 0.5 * i, y = k % 2 ? 0.1 : -0.1;
    glm::dvec3 expected(x, y, 0.0);
    // Joint 1 maps (x, y) to (1 - y, x - 1): turned 90 degrees about (1, 0).
    const glm::dvec3 turned(1.0 - y, x - 1.0, 0.0);
    if (i == 2) expected = 0.5 * (expected + turned);
    if (i > 2) expected = turned;
    EXPECT_NEAR(glm::distance(glm::dvec3(p.positions[k]), expected), 0.0, kTol) << "vertex " << k;
  }
  // The far end's normal stays +Z (a rotation about Z); the tip points up +Y.
  EXPECT_NEAR(p.normals.back().z, 1.0, kTol);
  EXPECT_NEAR(p.positions.back().y, 1.0, kTol);
}

// What the GPU skins (Primitive::skin): the bind pose, the weights normalised
// by the loader (0.3 and 0.3 become 0.5 each), joint indices into the scene's
// joint matrices ([0] the identity, then the skin's); the CPU reference
// skinning of that binding bends the strip as the closed form says.
TEST(AnimatedScene, SkinBindingAndReferenceSkinningBendTheStrip) {
  const Scene s = load_gltf(bent_strip());
  const Primitive& p = s.primitives.at(0);
  ASSERT_TRUE(p.skin);
  ASSERT_EQ(s.joint_matrices.size(), 3u);
  EXPECT_EQ(s.joint_matrices[0], glm::dmat4(1.0));
  EXPECT_NEAR(glm::distance(glm::dvec3(p.skin->positions[9]), glm::dvec3(2.0, 0.1, 0.0)), 0.0, kTol);  // unmoved
  EXPECT_EQ(p.skin->joints[0][4], glm::uvec4(1, 2, 0, 0));  // the skin's joints 0 and 1
  EXPECT_NEAR(p.skin->weights[0][4].x, 0.5, 1e-7);
  EXPECT_NEAR(p.skin->weights[0][4].y, 0.5, 1e-7);
  EXPECT_EQ(p.skin->weights[1][4], glm::vec4(0.0f));
  const reference::SkinnedVertices v = reference::skin_vertices(s, p);
  for (size_t k = 0; k < v.positions.size(); ++k) {
    const int i = int(k / 2);
    const double x = 0.5 * i, y = k % 2 ? 0.1 : -0.1;
    const glm::dvec3 straight(x, y, 0.0), turned(1.0 - y, x - 1.0, 0.0);
    const glm::dvec3 expected = i < 2 ? straight : i == 2 ? 0.5 * (straight + turned) : turned;
    // Double arithmetic on the file's float inputs (0.1f is 0.1 to 1.5e-9).
    EXPECT_NEAR(glm::distance(v.positions[k], expected), 0.0, 1e-8) << "vertex " << k;
    EXPECT_NEAR(glm::distance(v.normals[k], glm::dvec3(0, 0, 1)), 0.0, 1e-12) << "vertex " << k;
  }
}

TEST(AnimatedScene, VerticesWithoutWeightsAreBoundToTheIdentity) {
  const Scene s = load_gltf(bent_strip([](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0"); }));
  const Primitive& p = s.primitives.at(0);
  ASSERT_TRUE(p.skin);
  for (size_t i = 0; i < p.skin->positions.size(); ++i) {
    EXPECT_EQ(p.skin->joints[0][i], glm::uvec4(0u));
    EXPECT_EQ(p.skin->weights[0][i], glm::vec4(1, 0, 0, 0));
  }
  const reference::SkinnedVertices v = reference::skin_vertices(s, p);
  for (size_t i = 0; i < v.positions.size(); ++i)  // where the host leaves them: the bind pose
    EXPECT_NEAR(glm::distance(v.positions[i], glm::dvec3(p.positions[i])), 0.0, kTol);
}

// One triangle in the plane x + y = 0 (normal (1, 1, 0) / sqrt 2), skinned by
// two joint sets: JOINTS_0 gives joint 0 weight 0.5, JOINTS_1 gives joint 1
// weight 0.5. Both joints are scaled (2, 1, 1) about the origin, joint 1 also
// moved by (0, 0, 4): positions are the average, normals the inverse transpose.
TEST(AnimatedScene, SecondJointSetAndNonUniformScaleSkinNormalsByTheInverseTranspose) {
  GltfWriter w;
  test::TestMesh m;
  m.positions = {{1, -1, 0}, {0, 0, 1}, {-1, 1, 0}};
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  m.normals = {n, n, n};
  m.indices = {0, 1, 2};
  const int mesh = w.add_mesh(m, -1);
  auto& prim = w.json()["meshes"][mesh]["primitives"][0];
  prim["attributes"]["JOINTS_0"] = w.add_joints_accessor({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  prim["attributes"]["WEIGHTS_0"] = w.add_float_accessor({0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0, 0, 0}, "VEC4");
  prim["attributes"]["JOINTS_1"] = w.add_joints_accessor({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
  prim["attributes"]["WEIGHTS_1"] = w.add_float_accessor({0.5f, 0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0, 0, 0}, "VEC4");
  const int j0 = w.add_node({{"scale", {2, 1, 1}}});
  const int j1 = w.add_node({{"scale", {2, 1, 1}}, {"translation", {0, 0, 4}}});
  w.add_node({{"mesh", mesh}, {"skin", 0}});
  json skin;
  skin["joints"] = json::array({j0, j1});  // no inverseBindMatrices: identity
  w.json()["skins"] = json::array({skin});
  const Scene s = load_gltf(w.write(test::make_temp_dir("anim") + "/scaled.gltf"));
  const Primitive& p = s.primitives.at(0);
  EXPECT_NEAR(glm::distance(glm::dvec3(p.positions[0]), glm::dvec3(2, -1, 2)), 0.0, kTol);  // (2x, y, z + 2)
  EXPECT_NEAR(glm::distance(glm::dvec3(p.positions[1]), glm::dvec3(0, 0, 3)), 0.0, kTol);
  // The surface x/2 + y = 0 after the scale: its normal is (1/2, 1, 0) normalised, not (2, 1, 0).
  const glm::dvec3 expected = glm::normalize(glm::dvec3(0.5, 1.0, 0.0));
  for (const glm::vec3& v : p.normals) EXPECT_NEAR(glm::distance(glm::dvec3(v), expected), 0.0, kTol);
  // The reference, from the binding's two sets, by inverse(transpose(M)): the same.
  const reference::SkinnedVertices r = reference::skin_vertices(s, p);
  EXPECT_NEAR(glm::distance(r.positions[0], glm::dvec3(2, -1, 2)), 0.0, 1e-12);
  for (const glm::dvec3& v : r.normals) EXPECT_NEAR(glm::distance(v, expected), 0.0, 1e-7);  // from the float normal
}

// Hostile skins: one clear error naming what is wrong, never a crash or NaN geometry.
std::string load_error(const std::string& path) {
  try {
    const Scene s = load_gltf(path);
    for (const Primitive& p : s.primitives)
      for (const glm::vec3& v : p.positions) EXPECT_TRUE(std::isfinite(v.x + v.y + v.z));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(AnimatedScene, HostileSkinsAreOneErrorLine) {
  // A joint index past the skin's two joints.
  EXPECT_NE(load_error(bent_strip([](json& d) { d["skins"][0]["joints"] = json::array({d["skins"][0]["joints"][0]}); }))
                .find("past the skin's 1"),
            std::string::npos);
  // Fewer inverse bind matrices than joints.
  EXPECT_NE(load_error(bent_strip([](json& d) {
              d["skins"][0]["joints"].push_back(d["skins"][0]["joints"][0]);
            })).find("skins[0].inverseBindMatrices: 2 matrices for 3 joints"),
            std::string::npos);
  // A joint that is not a node.
  EXPECT_NE(load_error(bent_strip([](json& d) { d["skins"][0]["joints"][1] = 99; })).find("99"), std::string::npos);
  // A skin index past the skins.
  EXPECT_NE(load_error(bent_strip([](json& d) { d["nodes"][2]["skin"] = 5; })).find("skin"), std::string::npos);
}

TEST(AnimatedScene, SkinnedVerticesWithoutWeightsWarnAndStayFinite) {
  const std::string f = bent_strip([](json& d) {
    auto& attributes = d["meshes"][0]["primitives"][0]["attributes"];
    attributes.erase("WEIGHTS_0");  // JOINTS_0 without WEIGHTS_0: no usable weights at all
  });
  const Scene s = load_gltf(f);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("10 vertex(es) with no usable skin weights"), std::string::npos) << s.warnings[0];
}

TEST(AnimatedScene, UnreadableOrUnusableChannelsWarn) {
  const std::string f = translated_square("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0});
  auto with = [&](const std::function<void(json&)>& edit) {
    std::ifstream in(f);
    json d = json::parse(in);
    edit(d);
    return load_gltf(test::write_json(d, test::make_temp_dir("anim") + "/edited.gltf"));
  };
  const Scene missing_output = with([](json& d) { d["animations"][0]["samplers"][0]["output"] = 40; });
  ASSERT_EQ(missing_output.warnings.size(), 1u);
  EXPECT_NE(missing_output.warnings[0].find("accessors[40] does not exist"), std::string::npos) << missing_output.warnings[0];
  const Scene pointer = with([](json& d) { d["animations"][0]["channels"][0]["target"]["path"] = "pointer"; });
  ASSERT_EQ(pointer.warnings.size(), 1u);
  EXPECT_NE(pointer.warnings[0].find("is not one vkphong animates"), std::string::npos) << pointer.warnings[0];
  const Scene weights = with([](json& d) { d["animations"][0]["channels"][0]["target"]["path"] = "weights"; });
  ASSERT_EQ(weights.warnings.size(), 1u);
  EXPECT_NE(weights.warnings[0].find("no morph targets"), std::string::npos) << weights.warnings[0];
  const Scene interpolation = with([](json& d) { d["animations"][0]["samplers"][0]["interpolation"] = "BOUNCE"; });
  ASSERT_EQ(interpolation.warnings.size(), 1u);
  EXPECT_NE(interpolation.warnings[0].find("unknown interpolation"), std::string::npos) << interpolation.warnings[0];
}

TEST(AnimatedScene, MalformedChannelsWarnByNameAndAnimateNothing) {
  // Times that go backwards: the channel is dropped, the square stays at rest.
  const std::string f = translated_square("LINEAR", {1, 0.5}, {0, 0, 0, 4, 0, 0});
  const Scene s = load_at(f, 0.75);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("animations[0].channels[0] (nodes[0].translation)"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("strictly increasing"), std::string::npos) << s.warnings[0];
  EXPECT_NEAR(centroid(s).x, 0.0, kTol);
  // Too few outputs for the keys.
  const Scene short_values = load_at(translated_square("LINEAR", {0, 1, 2}, {0, 0, 0, 4, 0, 0}), 0.5);
  ASSERT_FALSE(short_values.warnings.empty());
  EXPECT_NE(short_values.warnings[0].find("output values for 3 keys"), std::string::npos) << short_values.warnings[0];
}

TEST(AnimatedScene, ChannelTargetingAMissingNodeWarns) {
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(test::grid_plane(0.5f, 1), -1)}});
  const int in = w.add_float_accessor({0, 1}, "SCALAR"), out = w.add_float_accessor({0, 0, 0, 1, 1, 1}, "VEC3");
  w.json()["animations"] = one_channel(7, "scale", in, out);
  const std::string f = w.write(test::make_temp_dir("anim") + "/missing.gltf");
  // The document check may refuse the dangling index first; either way one clear line naming it.
  try {
    const Scene s = load_gltf(f);
    ASSERT_FALSE(s.warnings.empty());
    EXPECT_NE(s.warnings[0].find("nodes[7]"), std::string::npos) << s.warnings[0];
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
  }
}

TEST(AnimatedScene, UnknownAnimationIsAUsageError) {
  const std::string f = translated_square("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0});
  EXPECT_THROW(load_at(f, 0.0, "3"), Error);
  EXPECT_THROW(load_at(f, 0.0, "walk"), Error);
  EXPECT_NO_THROW(load_at(f, 0.0, "all"));
  EXPECT_NEAR(centroid(load_at(f, 0.5, "0")).x, 0.5, kTol);
  EXPECT_NEAR(centroid(load_at(f, 0.5, "animations[0]")).x, 0.5, kTol);  // the name it is listed under
}

}  // namespace
}  // namespace vkphong
