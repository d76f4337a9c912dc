// The glTF loader through its public entry point, vkphong::load_gltf: the
// third-party assets load with the facts their README states, every malformed
// file is rejected with one line naming the file and the offending object, and
// the conventions of docs/scene-format.md map to the numbers they promise.
// No Vulkan device needed.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "gltf_writer.h"
#include "scene/gltf_loader.h"
#include "scene/pbr_mapping.h"
#include "util/error.h"

namespace vkphong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::GltfWriter;
using test::make_temp_dir;
using test::TestMesh;

constexpr double kEps = 1e-6;

#define EXPECT_VEC3_NEAR(actual, ex, ey, ez, eps)          \
  do {                                                     \
    const auto _a = (actual);                              \
    EXPECT_NEAR(double(_a.x), double(ex), eps) << #actual; \
    EXPECT_NEAR(double(_a.y), double(ey), eps) << #actual; \
    EXPECT_NEAR(double(_a.z), double(ez), eps) << #actual; \
  } while (0)

// ---------------------------------------------------------------- helpers

std::string asset(const std::string& rel) { return *test::assets_dir() + "/" + rel; }

#define REQUIRE_ASSETS()                                                                              \
  do {                                                                                                \
    if (!test::assets_dir())                                                                          \
      GTEST_SKIP() << "test assets not found: set VKPHONG_ASSETS or provide <repo>/../shared/assets"; \
  } while (0)

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

json read_json(const std::string& path) {
  std::ifstream f(path);
  return json::parse(f);
}

// Rewrites a JSON glTF file in place.
void patch(const std::string& path, const std::function<void(json&)>& edit) {
  json doc = read_json(path);
  edit(doc);
  write_text(path, doc.dump(1));
}

// Loads `path` expecting failure; returns the error (or nullopt, after
// recording a test failure, when it loaded).
std::optional<Error> load_error(const std::string& path, const LoadOptions& options = {}) {
  try {
    load_gltf(path, options);
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": threw a non-vkphong exception: " << e.what();
    return std::nullopt;
  }
  ADD_FAILURE() << path << ": loaded, but should have been rejected";
  return std::nullopt;
}

// The rejection contract: kind Input (or Io), one line, starts with the path,
// and names every fragment in `names`.
void expect_rejected(const std::string& path, const std::vector<std::string>& names = {}) {
  SCOPED_TRACE(path);
  auto e = load_error(path);
  if (!e) return;
  const std::string what = e->what();
  if (std::getenv("VKPHONG_TEST_VERBOSE")) std::cout << "  rejected: " << what.substr(0, 300) << "\n";
  EXPECT_TRUE(e->kind() == ErrorKind::Input || e->kind() == ErrorKind::Io) << what;
  EXPECT_EQ(what.rfind(path + ":", 0), 0u) << "message does not start with the file path: " << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << "message spans lines: " << what;
  EXPECT_EQ(what.find('\r'), std::string::npos) << what;
  for (const std::string& n : names) EXPECT_NE(what.find(n), std::string::npos) << "does not name " << n << ": " << what;
}

// A triangle in z = 0, counter-clockwise seen from +Z.
TestMesh triangle(bool with_normals = true) {
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  if (with_normals) m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  return m;
}

// A valid one-triangle file in `dir`, optionally edited before it is written back.
std::string triangle_file(const std::string& dir, const std::string& name,
                          const std::function<void(json&)>& edit = nullptr) {
  GltfWriter w;
  int mesh = w.add_mesh(triangle(), -1);
  w.add_node({{"mesh", mesh}});
  std::string path = w.write(dir + "/" + name);
  if (edit) patch(path, edit);
  return path;
}

// A minimal file with an external (or any) buffer URI: POSITION float VEC3 x3
// at bytes 0..35, uint16 indices at 36..41, 44 bytes in all.
std::vector<unsigned char> triangle_buffer() {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t idx[3] = {0, 1, 2};
  std::vector<unsigned char> b(44, 0);
  std::memcpy(b.data(), pos, 36);
  std::memcpy(b.data() + 36, idx, 6);
  return b;
}

json triangle_json_with_uri(const std::string& uri) {
  return {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", {{{"nodes", {0}}}}},
          {"nodes", {{{"mesh", 0}}}},
          {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
          {"accessors",
           {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
             {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
            {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
          {"bufferViews",
           {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
            {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
          {"buffers", {{{"byteLength", 44}, {"uri", uri}}}}};
}

glm::dvec3 face_normal(const Primitive& p, size_t t) {
  glm::dvec3 a(p.positions[p.indices[3 * t]]), b(p.positions[p.indices[3 * t + 1]]),
      c(p.positions[p.indices[3 * t + 2]]);
  return glm::normalize(glm::cross(b - a, c - a));
}

// ------------------------------------------------- the README's assets load

struct AssetCase {
  const char* path;
  size_t triangles;
};

class LoaderAssetLoads : public ::testing::TestWithParam<AssetCase> {};

TEST_P(LoaderAssetLoads, LoadsWithTheReadmeTriangleCount) {
  REQUIRE_ASSETS();
  const std::string path = asset(GetParam().path);
  Scene s;
  ASSERT_NO_THROW(s = load_gltf(path)) << path;
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.triangle_count(), GetParam().triangles) << path;
  EXPECT_FALSE(s.materials.empty());
  for (const Primitive& p : s.primitives) {
    ASSERT_EQ(p.normals.size(), p.positions.size()) << p.name;
    ASSERT_EQ(p.indices.size() % 3, 0u) << p.name;
    EXPECT_LT(p.material, s.materials.size()) << p.name;
    for (uint32_t i : p.indices) ASSERT_LT(i, p.positions.size()) << p.name;
    for (const glm::vec3& n : p.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << p.name;
    if (!p.colors.empty()) {
      EXPECT_EQ(p.colors.size(), p.positions.size()) << p.name;
    }
  }
}

// Triangle counts from the README table (index count / 3, summed over primitive instances).
INSTANTIATE_TEST_SUITE_P(
    Readme, LoaderAssetLoads,
    ::testing::Values(AssetCase{"khronos/Box/Box.gltf", 12}, AssetCase{"khronos/Box/Box-MaterialsCommon.gltf", 12},
                      AssetCase{"khronos/BoxAnimated/BoxAnimated.gltf", 254},
                      AssetCase{"khronos/BoxAnimated/BoxAnimated-MaterialsCommon.gltf", 254},
                      AssetCase{"khronos/BoxInterleaved/BoxInterleaved-MaterialsCommon.gltf", 12},
                      AssetCase{"khronos/BoxTextured/BoxTextured.gltf", 12},
                      AssetCase{"khronos/BoxTextured/BoxTextured-MaterialsCommon.gltf", 12},
                      AssetCase{"khronos/BoxVertexColors/BoxVertexColors.gltf", 12},
                      AssetCase{"khronos/Cameras/Cameras.gltf", 2},
                      AssetCase{"khronos/OrientationTest/OrientationTest.gltf", 524},
                      // One mesh of 1 triangle drawn by 2 nodes: 2 triangles in the Scene.
                      AssetCase{"khronos/SimpleMeshes/SimpleMeshes.gltf", 2},
                      AssetCase{"khronos/SimpleSparseAccessor/SimpleSparseAccessor.gltf", 12},
                      AssetCase{"khronos/TextureCoordinateTest/TextureCoordinateTest.gltf", 10},
                      AssetCase{"khronos/Triangle/Triangle.gltf", 1},
                      AssetCase{"khronos/TriangleWithoutIndices/TriangleWithoutIndices.gltf", 1},
                      AssetCase{"tinygltf/Cube/Cube.gltf", 12},
                      AssetCase{"tinygltf/Cube-texture-ext/Cube-textransform.gltf", 12},
                      AssetCase{"tinygltf/box01.glb", 12},
                      AssetCase{"tinygltf/zero-sized-bin-chunk-issue-440.glb", 1},
                      AssetCase{"tinygltf/CubeImageUriSpaces/CubeImageUriSpaces.gltf", 12},
                      AssetCase{"tinygltf/CubeImageUriSpaces/CubeImageUriMultipleSpaces.gltf", 12}),
    [](const ::testing::TestParamInfo<AssetCase>& info) {
      std::string n = fs::path(info.param.path).stem().string();
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(LoaderAssets, BoxHierarchyAppliesTheRootMatrix) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/Box/Box.gltf"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  EXPECT_EQ(p.triangle_count(), 12u);
  ASSERT_EQ(p.positions.size(), 24u);
  // nodes[0].matrix (column-major) maps (x, y, z) to (x, z, -y); nodes[1] is the identity.
  // Vertex 0 is (-0.5, -0.5, 0.5) with normal (0, 0, 1) in the file.
  EXPECT_VEC3_NEAR(p.positions[0], -0.5, 0.5, 0.5, kEps);
  EXPECT_VEC3_NEAR(p.normals[0], 0, 1, 0, kEps);
  EXPECT_FALSE(p.generated_normals);
  EXPECT_VEC3_NEAR(s.bounds_min, -0.5, -0.5, -0.5, kEps);
  EXPECT_VEC3_NEAR(s.bounds_max, 0.5, 0.5, 0.5, kEps);
  // PBR baseColorFactor (0.8, 0, 0), metallic 1 and roughness 1 by default: a metal,
  // whose ambient is its specular albedo F0 E(1) (docs/scene-format.md, the derived mapping).
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_VEC3_NEAR(s.materials[0].ambient, 0.8 * pbr_lobe_albedo(1.0), 0, 0, 1e-6);
  EXPECT_VEC3_NEAR(s.materials[0].diffuse, 0, 0, 0, 1e-12);
  EXPECT_EQ(s.materials[0].specular_model, SpecularModel::Blinn);
}

TEST(LoaderAssets, SimpleMeshesInstancesOneMeshTwice) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/SimpleMeshes/SimpleMeshes.gltf"));  // no top-level "scene": scenes[0]
  ASSERT_EQ(s.primitives.size(), 2u);
  // nodes[0] draws it in place, nodes[1] translated by (1, 0, 0); vertices (0,0,0), (1,0,0), (0,1,0).
  const Primitive& a = s.primitives[0];
  const Primitive& b = s.primitives[1];
  ASSERT_EQ(a.positions.size(), 3u);
  ASSERT_EQ(b.positions.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_VEC3_NEAR(b.positions[i] - a.positions[i], 1, 0, 0, kEps);
  EXPECT_VEC3_NEAR(a.positions[1], 1, 0, 0, kEps);
  EXPECT_VEC3_NEAR(b.positions[1], 2, 0, 0, kEps);
  EXPECT_EQ(a.material, b.material);  // no material: the one default material
}

TEST(LoaderAssets, SimpleSparseAccessorSubstitutesValues) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/SimpleSparseAccessor/SimpleSparseAccessor.gltf"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  ASSERT_EQ(p.positions.size(), 14u);
  // sparse.indices = 8, 10, 12 (uint16 in bufferViews[2]); values (1,2,0), (3,3,0), (5,4,0)
  // in bufferViews[3], replacing the base (1,1,0), (3,1,0), (5,1,0).
  EXPECT_VEC3_NEAR(p.positions[8], 1, 2, 0, kEps);
  EXPECT_VEC3_NEAR(p.positions[10], 3, 3, 0, kEps);
  EXPECT_VEC3_NEAR(p.positions[12], 5, 4, 0, kEps);
  EXPECT_VEC3_NEAR(p.positions[0], 0, 0, 0, kEps);  // untouched
  EXPECT_NEAR(s.bounds_max.y, 4.0, kEps);            // the declared max includes the displaced vertex
}

TEST(LoaderAssets, CamerasPerspectiveAndOrthographic) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/Cameras/Cameras.gltf"));
  ASSERT_EQ(s.cameras.size(), 2u);
  const Camera& persp = s.cameras[0];
  const Camera& ortho = s.cameras[1];
  EXPECT_EQ(persp.projection, Camera::Projection::Perspective);
  EXPECT_DOUBLE_EQ(persp.aspect_ratio, 1.0);
  EXPECT_DOUBLE_EQ(persp.yfov, 0.7);
  EXPECT_DOUBLE_EQ(persp.znear, 0.01);
  EXPECT_DOUBLE_EQ(persp.zfar, 100.0);
  EXPECT_VEC3_NEAR(persp.eye(), 0.5, 0.5, 3.0, kEps);
  EXPECT_EQ(ortho.projection, Camera::Projection::Orthographic);
  EXPECT_DOUBLE_EQ(ortho.xmag, 1.0);
  EXPECT_DOUBLE_EQ(ortho.ymag, 1.0);
  EXPECT_VEC3_NEAR(ortho.eye(), 0.5, 0.5, 3.0, kEps);
  EXPECT_FALSE(persp.synthesized);
  // The mesh has no material: the default one.
  ASSERT_EQ(s.primitives.size(), 1u);
  ASSERT_LT(s.primitives[0].material, s.materials.size());
}

TEST(LoaderAssets, TriangleWithoutIndices) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/TriangleWithoutIndices/TriangleWithoutIndices.gltf"));
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(s.primitives[0].triangle_count(), 1u);
  EXPECT_TRUE(s.primitives[0].generated_normals);  // POSITION only
}

TEST(LoaderAssets, BoxVertexColorsHasColor0) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/BoxVertexColors/BoxVertexColors.gltf"));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  ASSERT_EQ(p.colors.size(), p.positions.size());
  bool some_not_white = false;
  for (const glm::vec4& c : p.colors) some_not_white |= (c.r < 0.99f || c.g < 0.99f || c.b < 0.99f);
  EXPECT_TRUE(some_not_white);
}

TEST(LoaderAssets, BoxMaterialsCommonIsPhongWithShininess256) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/Box/Box-MaterialsCommon.gltf"));
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.specular_model, SpecularModel::Phong);
  EXPECT_TRUE(m.lit);
  EXPECT_DOUBLE_EQ(m.shininess, 256.0);
  EXPECT_VEC3_NEAR(m.diffuse, 0.800000011920929, 0, 0, 1e-9);
  EXPECT_VEC3_NEAR(m.specular, 0.2, 0.2, 0.2, 1e-7);
  EXPECT_DOUBLE_EQ(m.opacity, 1.0);
  EXPECT_EQ(s.triangle_count(), 12u);
}

TEST(LoaderAssets, BoxAnimatedMaterialsCommonLight) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/BoxAnimated/BoxAnimated-MaterialsCommon.gltf"));
  ASSERT_EQ(s.materials.size(), 2u);
  for (const Material& m : s.materials) {
    EXPECT_EQ(m.specular_model, SpecularModel::Phong);
    EXPECT_DOUBLE_EQ(m.shininess, 256.0);
  }
  // The file's one light is a KHR_materials_common directional light on nodes[0]
  // (root extensions.KHR_materials_common is the light array), colour white.
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  EXPECT_VEC3_NEAR(s.lights[0].intensity, 1, 1, 1, 1e-9);
  // nodes[0]'s matrix: the light travels along the node's local -Z.
  EXPECT_VEC3_NEAR(s.lights[0].direction, 0.6123724579811096, -0.5, -0.6123724579811096, 1e-7);
  EXPECT_VEC3_NEAR(s.lights[0].position, -2, 2, 2, 1e-7);
}

TEST(LoaderAssets, OrientationTestHas13Primitives) {
  REQUIRE_ASSETS();
  Scene s = load_gltf(asset("khronos/OrientationTest/OrientationTest.gltf"));
  EXPECT_EQ(s.primitives.size(), 13u);
  EXPECT_EQ(s.triangle_count(), 524u);
}

// ------------------------------------------------ malformed assets rejected

TEST(LoaderMalformed, IntegerOutOfBounds) {
  REQUIRE_ASSETS();
  // bufferViews[0].byteLength is 1e300; tinygltf itself calls it "not a positive integer".
  expect_rejected(asset("malformed/BoundsChecking/integer-out-of-bounds.gltf"), {"byteLength"});
}

TEST(LoaderMalformed, InvalidBufferIndex) {
  REQUIRE_ASSETS();
  expect_rejected(asset("malformed/BoundsChecking/invalid-buffer-index.gltf"), {"buffer"});
}

TEST(LoaderMalformed, InvalidBufferViewIndex) {
  REQUIRE_ASSETS();
  expect_rejected(asset("malformed/BoundsChecking/invalid-buffer-view-index.gltf"), {"bufferView"});
}

TEST(LoaderMalformed, InvalidPrimitiveIndices) {
  REQUIRE_ASSETS();
  expect_rejected(asset("malformed/BoundsChecking/invalid-primitive-indices.gltf"), {"indices"});
}

// ------------------------------------------------- hand-made broken files

class LoaderRejects : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("loader"); }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

TEST_F(LoaderRejects, MissingFileIsIo) {
  auto e = load_error(file("nope.gltf"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::Io);
  EXPECT_EQ(std::string(e->what()).rfind(file("nope.gltf") + ":", 0), 0u) << e->what();
}

TEST_F(LoaderRejects, EmptyFile) {
  write_text(file("empty.gltf"), "");
  expect_rejected(file("empty.gltf"), {"empty"});
}

TEST_F(LoaderRejects, NotJson) {
  write_text(file("text.gltf"), "this is not JSON at all\nsecond line\n");
  expect_rejected(file("text.gltf"));
}

TEST_F(LoaderRejects, TruncatedJson) {
  const std::string good = triangle_file(dir_, "good.gltf");
  std::ifstream in(good);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_text(file("truncated.gltf"), text.substr(0, text.size() / 2));
  expect_rejected(file("truncated.gltf"));
}

std::vector<unsigned char> glb(uint32_t magic_fix, uint32_t version, int32_t chunk_length_delta) {
  std::string js = triangle_json_with_uri("").dump();
  json doc = json::parse(js);
  doc["buffers"][0].erase("uri");
  js = doc.dump();
  while (js.size() % 4) js += ' ';
  std::vector<unsigned char> bin = triangle_buffer();
  const uint32_t total = uint32_t(12 + 8 + js.size() + 8 + bin.size());
  std::vector<unsigned char> out;
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back((v >> (8 * i)) & 0xff);
  };
  u32(magic_fix);
  u32(version);
  u32(total);
  u32(uint32_t(int64_t(js.size()) + chunk_length_delta));
  u32(0x4E4F534A);  // JSON
  out.insert(out.end(), js.begin(), js.end());
  u32(uint32_t(bin.size()));
  u32(0x004E4942);  // BIN
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"

TEST_F(LoaderRejects, GlbControlLoads) {
  write_bytes(file("good.glb"), glb(kGlbMagic, 2, 0));
  Scene s = load_gltf(file("good.glb"));
  EXPECT_EQ(s.triangle_count(), 1u);
}

TEST_F(LoaderRejects, GlbBadMagic) {
  write_bytes(file("magic.glb"), glb(0x58546C67 /* "glTX" */, 2, 0));
  expect_rejected(file("magic.glb"));
}

TEST_F(LoaderRejects, GlbBadVersion) {
  write_bytes(file("version.glb"), glb(kGlbMagic, 1, 0));
  expect_rejected(file("version.glb"), {"version"});
}

TEST_F(LoaderRejects, GlbChunkLengthPastTheEnd) {
  write_bytes(file("chunk.glb"), glb(kGlbMagic, 2, 100000));
  expect_rejected(file("chunk.glb"));
}

TEST_F(LoaderRejects, GlbTruncated) {
  auto bytes = glb(kGlbMagic, 2, 0);
  bytes.resize(15);
  write_bytes(file("short.glb"), bytes);
  expect_rejected(file("short.glb"));
}

TEST_F(LoaderRejects, AccessorPastTheEndOfItsBufferView) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["accessors"][0]["count"] = 4; });
  expect_rejected(p, {"accessors[0]", "bufferViews[0]"});
  p = triangle_file(dir_, "b.gltf", [](json& d) { d["accessors"][0]["byteOffset"] = 4; });
  expect_rejected(p, {"accessors[0]"});
}

TEST_F(LoaderRejects, BufferViewPastTheEndOfItsBuffer) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["bufferViews"][0]["byteLength"] = 4000; });
  expect_rejected(p, {"bufferViews[0]"});
}

TEST_F(LoaderRejects, IndexPastTheVertexCount) {
  GltfWriter w;
  TestMesh m = triangle();
  m.indices = {0, 1, 3};
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  const std::string p = w.write(file("index.gltf"));
  // GltfWriter's accessors: 0 POSITION, 1 NORMAL, 2 indices.
  expect_rejected(p, {"accessors[2]"});
}

TEST_F(LoaderRejects, CountThatWouldOverflowASize) {
  const double big = std::ldexp(1.0, 62);
  std::string p = triangle_file(dir_, "a.gltf", [&](json& d) { d["accessors"][0]["count"] = uint64_t(big); });
  expect_rejected(p, {"accessors[0]"});
  p = triangle_file(dir_, "b.gltf", [&](json& d) { d["accessors"][2]["count"] = uint64_t(big); });
  expect_rejected(p, {"accessors[2]"});
  // byteOffset near 2^64: offset + length must not wrap around.
  p = triangle_file(dir_, "c.gltf", [&](json& d) { d["bufferViews"][0]["byteOffset"] = uint64_t(18446744073709551000ull); });
  expect_rejected(p);
}

TEST_F(LoaderRejects, MissingPosition) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) {
    d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
  });
  expect_rejected(p, {"meshes[0].primitives[0]", "POSITION"});
}

TEST_F(LoaderRejects, NormalAsVec2) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["accessors"][1]["type"] = "VEC2"; });
  expect_rejected(p, {"accessors[1]"});
}

TEST_F(LoaderRejects, DanglingMaterial) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["meshes"][0]["primitives"][0]["material"] = 3; });
  expect_rejected(p, {"material"});
}

TEST_F(LoaderRejects, DanglingMesh) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["nodes"][0]["mesh"] = 7; });
  expect_rejected(p, {"nodes[0]", "mesh"});
}

TEST_F(LoaderRejects, DanglingCamera) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["nodes"][0]["camera"] = 0; });
  expect_rejected(p, {"nodes[0]", "camera"});
}

TEST_F(LoaderRejects, DanglingLight) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) {
    d["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    d["scenes"][0]["nodes"].push_back(1);
  });
  expect_rejected(p, {"nodes[1]", "light"});
}

TEST_F(LoaderRejects, DanglingNode) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) { d["scenes"][0]["nodes"].push_back(9); });
  expect_rejected(p, {"nodes[9]"});
  p = triangle_file(dir_, "b.gltf", [](json& d) { d["nodes"][0]["children"] = {5}; });
  expect_rejected(p, {"nodes[5]"});
}

TEST_F(LoaderRejects, NodeCycle) {
  std::string p = triangle_file(dir_, "a.gltf", [](json& d) {
    d["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
    d["scenes"][0]["nodes"] = {0};
  });
  expect_rejected(p, {"nodes[0]", "cycle"});
  // Also when there is no scene (every root node is drawn): a pure cycle has no root.
  p = triangle_file(dir_, "b.gltf", [](json& d) {
    d["nodes"] = {{{"mesh", 0}, {"children", {0}}}};
    d["scenes"][0]["nodes"] = {0};
  });
  expect_rejected(p, {"nodes[0]", "cycle"});
}

TEST_F(LoaderRejects, ExternalBufferOutsideTheSceneFolder) {
  fs::create_directories(file("scene"));
  write_bytes(file("outside.bin"), triangle_buffer());  // exists, but outside the scene's folder
  const std::string p = file("scene/up.gltf");
  write_text(p, triangle_json_with_uri("../outside.bin").dump());
  expect_rejected(p, {"../outside.bin", "scene's folder"});

  // Control: the same bytes inside the folder load.
  write_bytes(file("scene/inside.bin"), triangle_buffer());
  write_text(file("scene/in.gltf"), triangle_json_with_uri("inside.bin").dump());
  EXPECT_EQ(load_gltf(file("scene/in.gltf")).triangle_count(), 1u);
}

TEST_F(LoaderRejects, AbsoluteBufferUriIsNotRead) {
  const std::string p = file("abs.gltf");
  write_text(p, triangle_json_with_uri("/etc/passwd").dump());
  expect_rejected(p, {"/etc/passwd"});
  // The same with an absolute path to a file of exactly the right size.
  write_bytes(file("abs.bin"), triangle_buffer());
  write_text(p, triangle_json_with_uri(fs::absolute(file("abs.bin")).string()).dump());
  fs::create_directories(file("other"));
  const std::string q = file("other/abs.gltf");
  write_text(q, triangle_json_with_uri(fs::absolute(file("abs.bin")).string()).dump());
  expect_rejected(q, {"abs.bin"});
}

TEST_F(LoaderRejects, MissingExternalFile) {
  const std::string p = file("missing.gltf");
  write_text(p, triangle_json_with_uri("missing.bin").dump());
  expect_rejected(p, {"missing.bin"});
}

TEST_F(LoaderRejects, ExternalFileOfTheWrongSize) {
  const std::string p = file("short.gltf");
  write_bytes(file("short.bin"), std::vector<unsigned char>(10, 0));
  write_text(p, triangle_json_with_uri("short.bin").dump());
  expect_rejected(p);
}

TEST_F(LoaderRejects, BadBase64) {
  std::string p = file("b64.gltf");
  write_text(p, triangle_json_with_uri("data:application/octet-stream;base64,!!!!****").dump());
  expect_rejected(p);
  // A valid payload with junk after it: a strict decoder rejects it rather than
  // keeping the prefix. Build the prefix from the good triangle buffer.
  const std::string good = triangle_file(dir_, "good.gltf");
  const std::string uri = read_json(good)["buffers"][0]["uri"];
  const size_t bytes = read_json(good)["buffers"][0]["byteLength"];
  p = triangle_file(dir_, "junk.gltf", [&](json& d) {
    d["buffers"][0]["uri"] = uri + "#not*base64";
    d["buffers"][0]["byteLength"] = bytes;
  });
  expect_rejected(p, {"buffers[0]"});
}

TEST_F(LoaderRejects, TildeIsNotExpandedToHome) {
  const std::string home = file("home");
  fs::create_directories(home);
  write_bytes(home + "/x.bin", triangle_buffer());
  const char* old = std::getenv("HOME");
  const std::string saved = old ? old : "";
  setenv("HOME", home.c_str(), 1);
  fs::create_directories(file("scene"));
  const std::string p = file("scene/tilde.gltf");
  write_text(p, triangle_json_with_uri("~/x.bin").dump());
  auto e = load_error(p);
  if (old) setenv("HOME", saved.c_str(), 1);
  else unsetenv("HOME");
  ASSERT_TRUE(e) << "\"~/x.bin\" was expanded to $HOME/x.bin";
  // Read literally, "~" is a folder inside the scene's folder.
  fs::create_directories(file("scene/~"));
  write_bytes(file("scene/~/x.bin"), triangle_buffer());
  EXPECT_EQ(load_gltf(p).triangle_count(), 1u);
}

TEST_F(LoaderRejects, InvalidCameras) {
  auto with_camera = [&](const std::string& name, const json& camera) {
    return triangle_file(dir_, name, [&](json& d) {
      d["cameras"] = {camera};
      d["nodes"].push_back({{"camera", 0}});
      d["scenes"][0]["nodes"].push_back(1);
    });
  };
  expect_rejected(with_camera("yfov0.gltf", {{"type", "perspective"}, {"perspective", {{"yfov", 0.0}, {"znear", 0.1}}}}),
                  {"cameras[0]"});
  expect_rejected(with_camera("znear.gltf", {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", -1.0}}}}),
                  {"cameras[0]"});
  expect_rejected(with_camera("zfar.gltf", {{"type", "perspective"},
                                            {"perspective", {{"yfov", 0.5}, {"znear", 1.0}, {"zfar", 0.5}}}}),
                  {"cameras[0]"});
  expect_rejected(with_camera("ortho.gltf", {{"type", "orthographic"},
                                             {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 2.0}, {"zfar", 1.0}}}}),
                  {"cameras[0]"});
  // Control: a valid camera loads.
  Scene s = load_gltf(with_camera("ok.gltf", {{"type", "perspective"},
                                              {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 10.0}}}}));
  EXPECT_EQ(s.cameras.size(), 1u);
}

std::string light_file(const std::string& dir, const std::string& name, const json& light) {
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(triangle(), -1)}});
  int l = w.add_light(light);
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", l}}}}}});
  return w.write(dir + "/" + name);
}

TEST_F(LoaderRejects, BadAttenuation) {
  expect_rejected(light_file(dir_, "zero.gltf", {{"type", "point"}, {"extras", {{"attenuation", {0, 0, 0}}}}}),
                  {"lights[0]", "attenuation"});
  expect_rejected(light_file(dir_, "neg.gltf", {{"type", "point"}, {"extras", {{"attenuation", {1, -0.5, 0}}}}}),
                  {"lights[0]", "attenuation"});
  expect_rejected(light_file(dir_, "short.gltf", {{"type", "point"}, {"extras", {{"attenuation", {1, 0}}}}}),
                  {"lights[0]", "attenuation"});
}

TEST_F(LoaderRejects, UnknownShadingExtra) {
  GltfWriter w;
  int m = w.add_common_material("PHONG", glm::vec3(0.1f), glm::vec3(0.5f), glm::vec3(0.3f), 10, {{"shading", "foo"}});
  w.add_node({{"mesh", w.add_mesh(triangle(), m)}});
  expect_rejected(w.write(file("shading.gltf")), {"materials[0].extras.shading", "foo"});
}

TEST_F(LoaderRejects, UnknownTechnique) {
  GltfWriter w;
  int m = w.add_common_material("FOO", glm::vec3(0.1f), glm::vec3(0.5f), glm::vec3(0.3f), 10);
  w.add_node({{"mesh", w.add_mesh(triangle(), m)}});
  expect_rejected(w.write(file("technique.gltf")), {"materials[0]", "technique", "FOO"});
}

TEST_F(LoaderRejects, UnsupportedRequiredExtension) {
  std::string p = triangle_file(dir_, "ext.gltf", [](json& d) {
    d["extensionsUsed"].push_back("EXT_required_thing");
    d["extensionsRequired"] = {"EXT_required_thing"};
  });
  expect_rejected(p, {"EXT_required_thing"});
  // Merely used (not required) is fine.
  p = triangle_file(dir_, "used.gltf", [](json& d) { d["extensionsUsed"].push_back("EXT_unknown_thing"); });
  EXPECT_NO_THROW(load_gltf(p));
}

TEST_F(LoaderRejects, OutOfRangeSceneIsUsage) {
  const std::string p = triangle_file(dir_, "a.gltf");
  LoadOptions o;
  o.scene = 1;
  auto e = load_error(p, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::Usage) << e->what();
  EXPECT_EQ(std::string(e->what()).find('\n'), std::string::npos);
}

// ------------------------------------------ robustness: the gaps

TEST_F(LoaderRejects, AbsoluteUrisAreRefusedByName) {
  // An absolute path to a file that exists and has the right size: refused as
  // absolute, before tinygltf looks for it (it would say "File not found").
  write_bytes(file("abs.bin"), triangle_buffer());
  const std::string abs = fs::absolute(file("abs.bin")).string();
  fs::create_directories(file("other"));
  for (const std::string& uri : {abs, std::string("/etc/passwd"), std::string("%2Fetc%2Fpasswd"),
                                 std::string("C:/Windows/win.ini"), std::string("\\\\server\\share\\x.bin"),
                                 std::string("file:///etc/passwd")}) {
    SCOPED_TRACE(uri);
    const std::string p = file("other/abs.gltf");
    write_text(p, triangle_json_with_uri(uri).dump());
    expect_rejected(p, {"buffers[0].uri", "refusing", "scene's folder"});
  }
  // Images are checked the same way.
  const std::string p = triangle_file(dir_, "img.gltf", [&](json& d) { d["images"] = {{{"uri", abs}}}; });
  expect_rejected(p, {"images[0].uri", "absolute", "scene's folder"});
}

TEST_F(LoaderRejects, DotDotEscapesAreRefusedByName) {
  fs::create_directories(file("scene/sub"));
  write_bytes(file("outside.bin"), triangle_buffer());
  write_bytes(file("scene/inside.bin"), triangle_buffer());
  const std::string p = file("scene/up.gltf");
  for (const std::string& uri : {std::string("../outside.bin"), std::string("sub/../../outside.bin"),
                                 std::string("%2e%2e/outside.bin"), std::string("..\\outside.bin")}) {
    SCOPED_TRACE(uri);
    write_text(p, triangle_json_with_uri(uri).dump());
    expect_rejected(p, {"buffers[0].uri", "../", "scene's folder"});
  }
  // Going down and back up inside the folder is fine.
  write_text(p, triangle_json_with_uri("sub/../inside.bin").dump());
  EXPECT_EQ(load_gltf(p).triangle_count(), 1u);
  write_text(p, triangle_json_with_uri("./inside.bin").dump());
  EXPECT_EQ(load_gltf(p).triangle_count(), 1u);
}

TEST_F(LoaderRejects, SymlinkOutOfTheFolderIsRefused) {
  fs::create_directories(file("scene"));
  write_bytes(file("outside.bin"), triangle_buffer());
  fs::create_symlink(file("outside.bin"), file("scene/link.bin"));
  const std::string p = file("scene/link.gltf");
  write_text(p, triangle_json_with_uri("link.bin").dump());
  expect_rejected(p, {"link.bin", "scene's folder"});
}

// tinygltf also looks for external files in the current directory; vkphong must not.
TEST_F(LoaderRejects, CurrentDirectoryIsNotSearched) {
  fs::create_directories(file("cwd"));
  fs::create_directories(file("scene"));
  write_bytes(file("cwd/only-in-cwd.bin"), triangle_buffer());
  const std::string p = file("scene/cwd.gltf");
  write_text(p, triangle_json_with_uri("only-in-cwd.bin").dump());
  const fs::path saved = fs::current_path();
  fs::current_path(file("cwd"));
  auto e = load_error(p);
  fs::current_path(saved);
  ASSERT_TRUE(e) << "the buffer was found in the current directory";
  EXPECT_NE(std::string(e->what()).find("only-in-cwd.bin"), std::string::npos) << e->what();
  // The same relative scene path, run from the scene's folder, does load.
  write_bytes(file("scene/only-in-cwd.bin"), triangle_buffer());
  fs::current_path(file("scene"));
  size_t triangles = 0;
  EXPECT_NO_THROW(triangles = load_gltf("cwd.gltf").triangle_count());
  fs::current_path(saved);
  EXPECT_EQ(triangles, 1u);
}

TEST_F(LoaderRejects, ErrorLinesAreCapped) {
  // A 1 MB attribute name quoted in the message (its value is not an accessor index).
  write_bytes(file("buffer.bin"), triangle_buffer());
  const std::string p = file("huge.gltf");
  json doc = triangle_json_with_uri("buffer.bin");
  doc["meshes"][0]["primitives"][0]["attributes"][std::string(1 << 20, 'A')] = "not an index";
  write_text(p, doc.dump());
  auto e = load_error(p);
  ASSERT_TRUE(e);
  const std::string what = e->what();
  EXPECT_LE(what.size(), p.size() + 2 + 300 + 3) << what.substr(0, 400);
  EXPECT_EQ(what.rfind(p + ": ", 0), 0u);
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(what.substr(what.size() - 3), "...");
}

TEST_F(LoaderRejects, DeeplyNestedJson) {
  // Written as text: nlohmann's own dump would recurse as deep.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string p = file("deep.gltf");
  write_text(p, "{\"asset\": {\"version\": \"2.0\"}, \"extras\": " + deep + "}");
  expect_rejected(p, {"nested"});
  // Brackets inside strings do not count.
  write_text(p, "{\"asset\": {\"version\": \"2.0\", \"extras\": \"" + std::string(100000, '[') + "\"}}");
  EXPECT_NO_THROW(load_gltf(p));
}

TEST_F(LoaderRejects, NodeInstanceExplosion) {
  // 40 levels, each listing the next twice: 2^40 instances from a tiny file.
  std::string p = triangle_file(dir_, "dag.gltf", [](json& d) {
    json nodes = json::array();
    for (int i = 0; i < 40; ++i) nodes.push_back({{"children", {i + 1, i + 1}}});
    nodes.push_back({{"mesh", 0}});
    d["nodes"] = nodes;
    d["scenes"][0]["nodes"] = {0};
  });
  expect_rejected(p, {"node instances"});
}

TEST_F(LoaderRejects, NodeInstancesAreCountedExactlyBeforeAnyIsBuilt) {
  // Three levels below the root, each listing the next twice: 1 + 2 + 4 + 8 = 15 node instances.
  std::string p = triangle_file(dir_, "dag3.gltf", [](json& d) {
    json nodes = json::array();
    for (int i = 0; i < 3; ++i) nodes.push_back({{"children", {i + 1, i + 1}}});
    nodes.push_back({{"mesh", 0}});
    d["nodes"] = nodes;
    d["scenes"][0]["nodes"] = {0};
  });
  LoadOptions o;
  o.max_node_instances = 15;
  EXPECT_EQ(load_gltf(p, o).primitives.size(), 8u);  // 15 are within a limit of 15; the leaf is drawn 8 times
  o.max_node_instances = 14;
  auto e = load_error(p, o);
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("more than 14 node instances"), std::string::npos) << e->what();
}

TEST_F(LoaderRejects, GeometryPastTheLimit) {
  // A POSITION accessor without a bufferView (all zeros) needs no bytes in the file.
  std::string p = triangle_file(dir_, "zeros.gltf", [](json& d) {
    d["accessors"][0].erase("bufferView");
    d["accessors"][0]["count"] = 1 << 27;
    d["accessors"][1].erase("bufferView");
    d["accessors"][1]["count"] = 1 << 27;
    d["meshes"][0]["primitives"][0].erase("indices");
  });
  expect_rejected(p, {"accessors[0]", "MiB of geometry"});
  // The limit is an option: a small one rejects even the one triangle.
  LoadOptions o;
  o.max_geometry_bytes = 64;
  auto e = load_error(triangle_file(dir_, "small.gltf"), o);
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("geometry"), std::string::npos) << e->what();
  // Instances count: one triangle instanced many times passes the limit too.
  o.max_geometry_bytes = 4096;
  p = triangle_file(dir_, "many.gltf", [](json& d) {
    d["nodes"] = {{{"children", json::array()}}, {{"mesh", 0}}};
    for (int i = 0; i < 100; ++i) d["nodes"][0]["children"].push_back(1);
  });
  e = load_error(p, o);
  ASSERT_TRUE(e);
  EXPECT_NE(std::string(e->what()).find("geometry"), std::string::npos) << e->what();
}

TEST_F(LoaderRejects, GlbHeaderLengths) {
  auto bytes = glb(kGlbMagic, 2, 0);
  // Container length past the end of the file.
  auto longer = bytes;
  longer[8] = 0xff;
  longer[9] = 0xff;
  write_bytes(file("len.glb"), longer);
  expect_rejected(file("len.glb"), {"length"});
  // JSON chunk length 0xffffffff: 20 + length must not wrap.
  auto chunk = bytes;
  for (int i = 12; i < 16; ++i) chunk[size_t(i)] = 0xff;
  write_bytes(file("chunk.glb"), chunk);
  expect_rejected(file("chunk.glb"), {"chunk"});
  // Chunk 0 of the wrong type.
  auto type = bytes;
  type[16] = 'X';
  write_bytes(file("type.glb"), type);
  expect_rejected(file("type.glb"), {"JSON"});
}

TEST_F(LoaderRejects, SparseIndicesOfASignedType) {
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(triangle(), -1)}});
  const std::string p = w.write(file("sparse.gltf"));
  patch(p, [](json& d) {
    // accessors[0] (POSITION) gets one sparse substitution whose index type is BYTE.
    d["accessors"][0]["sparse"] = {{"count", 1},
                                   {"indices", {{"bufferView", 2}, {"componentType", 5120}}},
                                   {"values", {{"bufferView", 0}}}};
  });
  expect_rejected(p, {"accessors[0].sparse.indices"});
}

TEST_F(LoaderRejects, FromMemoryNamesTheGivenName) {
  const std::string text = "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"uri\": \"../x.bin\", \"byteLength\": 4}]}";
  try {
    load_gltf_from_memory(std::vector<unsigned char>(text.begin(), text.end()), "mem.gltf", dir_);
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mem.gltf: buffers[0].uri: refusing", 0), 0u) << e.what();
  }
}

// KHR_materials_common lights: the root extension holds them (an array, an
// object with a "lights" array, or the 1.0 dictionary), a node places one.
std::string common_light_file(const std::string& dir, const std::string& name, const json& lights,
                              const json& ref = 0) {
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(triangle(), -1)}});
  w.add_node({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_materials_common", {{"light", ref}}}}}});
  w.json()["extensions"]["KHR_materials_common"] = lights;
  w.json()["extensionsUsed"].push_back("KHR_materials_common");
  return w.write(dir + "/" + name);
}

TEST_F(LoaderRejects, MaterialsCommonLightsBad) {
  auto one = [](const json& l) { return json::array({l}); };
  expect_rejected(common_light_file(dir_, "type.gltf", one({{"type", "laser"}})), {"type", "laser"});
  expect_rejected(common_light_file(dir_, "zero.gltf",
                                    one({{"type", "point"},
                                         {"point", {{"constantAttenuation", 0}, {"linearAttenuation", 0},
                                                    {"quadraticAttenuation", 0}}}})),
                  {"extensions.KHR_materials_common[0].point", "divides by zero"});
  expect_rejected(common_light_file(dir_, "neg.gltf",
                                    one({{"type", "spot"}, {"spot", {{"linearAttenuation", -1}}}})),
                  {"spot", "non-negative"});
  expect_rejected(common_light_file(dir_, "angle.gltf", one({{"type", "spot"}, {"spot", {{"falloffAngle", 4.0}}}})),
                  {"falloffAngle"});
  expect_rejected(common_light_file(dir_, "exp.gltf", one({{"type", "spot"}, {"spot", {{"falloffExponent", -2}}}})),
                  {"falloffExponent"});
  expect_rejected(common_light_file(dir_, "color.gltf", one({{"type", "point"}, {"point", {{"color", {1, 1}}}}})),
                  {"color"});
  expect_rejected(common_light_file(dir_, "dangling.gltf", one({{"type", "point"}}), 3),
                  {"nodes[1]", "KHR_materials_common[3]", "does not exist"});
}

class LoaderCommonLights : public LoaderRejects {};

TEST_F(LoaderCommonLights, TypesAndParameters) {
  const json lights = {
      {{"type", "ambient"}, {"ambient", {{"color", {0.1, 0.2, 0.3}}}}},
      {{"type", "directional"}, {"directional", {{"color", {1, 0.5, 0.25, 1}}}}},
      {{"type", "point"},
       {"point", {{"color", {2, 2, 2}}, {"constantAttenuation", 1}, {"linearAttenuation", 0.5},
                  {"quadraticAttenuation", 0.25}}}},
      {{"type", "spot"}, {"spot", {{"falloffAngle", 1.0}, {"falloffExponent", 8}}}},
      {{"type", "point"}},
  };
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(triangle(), -1)}});
  for (int i = 0; i < 5; ++i)
    w.add_node({{"translation", {double(i), 2, 3}}, {"extensions", {{"KHR_materials_common", {{"light", i}}}}}});
  w.json()["extensions"]["KHR_materials_common"] = lights;
  w.set_scene_extras({{"ambient", {0.5, 0.5, 0.5}}});
  Scene s = load_gltf(w.write(file("lights.gltf")));
  // The ambient light adds to the scene's Ia; the others become lights.
  EXPECT_VEC3_NEAR(s.ambient, 0.6, 0.7, 0.8, 1e-12);
  ASSERT_EQ(s.lights.size(), 4u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  EXPECT_VEC3_NEAR(s.lights[0].intensity, 1, 0.5, 0.25, 1e-12);
  EXPECT_VEC3_NEAR(s.lights[0].direction, 0, 0, -1, 1e-12);
  EXPECT_EQ(s.lights[1].type, LightType::Point);
  EXPECT_TRUE(s.lights[1].custom_attenuation);
  EXPECT_VEC3_NEAR(s.lights[1].attenuation, 1, 0.5, 0.25, 1e-12);
  EXPECT_VEC3_NEAR(s.lights[1].intensity, 2, 2, 2, 1e-12);
  EXPECT_VEC3_NEAR(s.lights[1].position, 2, 2, 3, 1e-12);
  EXPECT_EQ(s.lights[2].type, LightType::Spot);
  EXPECT_NEAR(s.lights[2].outer_cone_angle, 0.5, 1e-12);  // half the full apex angle
  EXPECT_NEAR(s.lights[2].inner_cone_angle, 0.0, 1e-12);
  ASSERT_TRUE(s.lights[2].spot_exponent);
  EXPECT_NEAR(*s.lights[2].spot_exponent, 8.0, 1e-12);
  EXPECT_VEC3_NEAR(s.lights[2].attenuation, 1, 0, 0, 1e-12);  // the schema's defaults
  // Defaults: white, attenuation [1, 0, 0].
  EXPECT_VEC3_NEAR(s.lights[3].intensity, 1, 1, 1, 1e-12);
  EXPECT_VEC3_NEAR(s.lights[3].attenuation, 1, 0, 0, 1e-12);
}

TEST_F(LoaderCommonLights, SpotDefaultsAndOtherForms) {
  // Spot defaults: falloffAngle pi (a hemisphere: outer cone pi/2), exponent 0;
  // the schema's "fallOff" spelling is read too.
  Scene s = load_gltf(common_light_file(dir_, "spot.gltf", json::array({{{"type", "spot"}}})));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_NEAR(s.lights[0].outer_cone_angle, M_PI / 2, 1e-12);
  EXPECT_NEAR(s.lights[0].spot_exponent.value_or(-1), 0.0, 1e-12);
  s = load_gltf(common_light_file(dir_, "spelling.gltf",
                                  json::array({{{"type", "spot"}, {"spot", {{"fallOffAngle", 0.5}, {"fallOffExponent", 2}}}}})));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_NEAR(s.lights[0].outer_cone_angle, 0.25, 1e-12);
  EXPECT_NEAR(s.lights[0].spot_exponent.value_or(-1), 2.0, 1e-12);
  // {"lights": [...]} and the glTF 1.0 dictionary with a string ID.
  s = load_gltf(common_light_file(dir_, "obj.gltf", {{"lights", json::array({{{"type", "point"}}})}}));
  ASSERT_EQ(s.lights.size(), 1u);
  s = load_gltf(common_light_file(dir_, "dict.gltf", {{"lights", {{"sun", {{"type", "directional"}}}}}}, "sun"));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
}

TEST_F(LoaderCommonLights, UnsupportedExtensionsAreNamedInOneWarning) {
  std::string p = triangle_file(dir_, "used.gltf", [](json& d) {
    d["extensionsUsed"] = {"KHR_texture_basisu", "EXT_unknown_thing", "KHR_materials_common"};
    // A second primitive, a line strip: drawn as lines (no longer "not supported").
    json lines = d["meshes"][0]["primitives"][0];
    lines["mode"] = 3;
    d["meshes"][0]["primitives"].push_back(lines);
  });
  Scene s = load_gltf(p);
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[1].topology, Topology::Lines);
  size_t lines = 0;
  std::string line;
  for (const std::string& w : s.warnings)
    if (w.find("not supported") != std::string::npos) {
      ++lines;
      line = w;
    }
  ASSERT_EQ(lines, 1u);
  for (const char* name : {"KTX2", "KHR_texture_basisu", "EXT_unknown_thing"})
    EXPECT_NE(line.find(name), std::string::npos) << name << ": " << line;
  EXPECT_EQ(line.find("points and lines"), std::string::npos) << line;
  EXPECT_EQ(line.find("KHR_materials_common"), std::string::npos) << line;
  // Required (not merely used): an error naming it.
  p = triangle_file(dir_, "req.gltf", [](json& d) { d["extensionsRequired"] = {"KHR_texture_basisu"}; });
  expect_rejected(p, {"KHR_texture_basisu"});
}

// ------------------------------------------------------------ conventions

class LoaderConventions : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("conventions"); }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  Scene load(GltfWriter& w, const std::string& name = "scene.gltf") { return load_gltf(w.write(dir_ + "/" + name)); }
  std::string dir_;
};

TEST_F(LoaderConventions, MaterialsCommonValues) {
  GltfWriter w;
  json phong = {{"extensions",
                 {{"KHR_materials_common",
                   {{"technique", "PHONG"},
                    {"values",
                     {{"ambient", {0.1, 0.2, 0.3, 1}},
                      {"diffuse", {0.4, 0.5, 0.6, 1}},
                      {"specular", {0.7, 0.8, 0.9, 1}},
                      {"shininess", 42},
                      {"emission", {0.01, 0.02, 0.03, 1}}}}}}}}};
  w.add_material(phong);
  w.add_common_material("BLINN", {0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}, 7);
  w.add_common_material("LAMBERT", {0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}, 7);
  w.add_common_material("CONSTANT", {0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}, 7);
  w.add_node({{"mesh", w.add_mesh(triangle(), 0)}});
  Scene s = load(w);
  ASSERT_EQ(s.materials.size(), 4u);
  const Material& p = s.materials[0];
  EXPECT_VEC3_NEAR(p.ambient, 0.1, 0.2, 0.3, 1e-12);
  EXPECT_VEC3_NEAR(p.diffuse, 0.4, 0.5, 0.6, 1e-12);
  EXPECT_VEC3_NEAR(p.specular, 0.7, 0.8, 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(p.shininess, 42.0);
  EXPECT_VEC3_NEAR(p.emission, 0.01, 0.02, 0.03, 1e-12);
  EXPECT_EQ(p.specular_model, SpecularModel::Phong);
  EXPECT_TRUE(p.lit);

  EXPECT_EQ(s.materials[1].specular_model, SpecularModel::Blinn);
  EXPECT_TRUE(s.materials[1].lit);
  EXPECT_DOUBLE_EQ(s.materials[1].shininess, 7.0);
  EXPECT_VEC3_NEAR(s.materials[1].specular, 0.3, 0.3, 0.3, 1e-7);

  EXPECT_EQ(s.materials[2].specular_model, SpecularModel::None);
  EXPECT_TRUE(s.materials[2].lit);
  EXPECT_VEC3_NEAR(s.materials[2].diffuse, 0.2, 0.2, 0.2, 1e-7);

  EXPECT_FALSE(s.materials[3].lit);
  EXPECT_EQ(s.materials[3].specular_model, SpecularModel::None);
  EXPECT_VEC3_NEAR(s.materials[3].ambient, 0.1, 0.1, 0.1, 1e-7);
}

TEST_F(LoaderConventions, ShadingExtra) {
  GltfWriter w;
  w.add_common_material("PHONG", glm::vec3(0), glm::vec3(1), glm::vec3(0), 1, {{"shading", "flat"}});
  w.add_common_material("PHONG", glm::vec3(0), glm::vec3(1), glm::vec3(0), 1, {{"shading", "gouraud"}});
  w.add_common_material("PHONG", glm::vec3(0), glm::vec3(1), glm::vec3(0), 1, {{"shading", "phong"}});
  w.add_common_material("PHONG", glm::vec3(0), glm::vec3(1), glm::vec3(0), 1);
  w.add_node({{"mesh", w.add_mesh(triangle(), 0)}});
  Scene s = load(w);
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_EQ(s.materials[0].shading, ShadingModel::Flat);
  EXPECT_EQ(s.materials[1].shading, ShadingModel::Gouraud);
  EXPECT_EQ(s.materials[2].shading, ShadingModel::Phong);
  EXPECT_FALSE(s.materials[3].shading.has_value());
}

// The derived mapping's closed forms (docs/scene-format.md), written out here:
// E(r) the polynomial fit, scale = (n + 2)/8 E / (1 - 2^-(n + 2)/2).
double documented_lobe_albedo(double r) {
  return 1.0 - r * r * r * (0.7308 - 5.7452 * r + 21.3175 * r * r - 24.5617 * r * r * r + 8.9528 * r * r * r * r);
}
double documented_lobe_scale(double r, double n) {
  return (n + 2.0) / 8.0 * documented_lobe_albedo(r) / (1.0 - std::pow(2.0, -(n + 2.0) / 2.0));
}

TEST_F(LoaderConventions, PbrMetallicRoughnessMapping) {
  GltfWriter w;
  // base (0.8, 0.4, 0.2), metallic 0.25, roughness 0.5: alpha = 0.25, n = 2/0.0625 - 2 = 30,
  //   F0 = 0.04 + (base - 0.04) 0.25 = (0.23, 0.13, 0.08), kd = 0.96 x 0.75 base,
  //   ks = F0 scale, ka = kd + F0 E, the tinted ks 0.25 base scale.
  w.add_material({{"pbrMetallicRoughness",
                   {{"baseColorFactor", {0.8, 0.4, 0.2, 1.0}}, {"metallicFactor", 0.25}, {"roughnessFactor", 0.5}}}});
  // Fully metallic, roughness 0.8: alpha = 0.64, n = 2/0.4096 - 2 = 2.8828125.
  w.add_material({{"pbrMetallicRoughness",
                   {{"baseColorFactor", {0.5, 0.6, 0.7, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.8}}}});
  // Roughness 1: n = 2 - 2 = 0 (the clamp's lower end, GGX's alpha = 1 lobe exactly).
  w.add_material({{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}});
  // Roughness 0.01: alpha = 1e-4, n = 2e8 - 2, clamped down to 1e6. Roughness 0: 1e6 too.
  w.add_material({{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.01}}}});
  w.add_material({{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.0}}}});
  // No pbrMetallicRoughness at all: glTF defaults base 1, metallic 1, roughness 1.
  w.add_material(json::object());
  w.add_node({{"mesh", w.add_mesh(triangle(), 0)}});
  Scene s = load(w);
  ASSERT_EQ(s.materials.size(), 6u);

  const Material& a = s.materials[0];
  const double sa = documented_lobe_scale(0.5, 30.0), ea = documented_lobe_albedo(0.5);
  EXPECT_VEC3_NEAR(a.diffuse, 0.576, 0.288, 0.144, 1e-12);
  EXPECT_VEC3_NEAR(a.specular, 0.23 * sa, 0.13 * sa, 0.08 * sa, 1e-12);
  EXPECT_VEC3_NEAR(a.ambient, 0.576 + 0.23 * ea, 0.288 + 0.13 * ea, 0.144 + 0.08 * ea, 1e-12);
  EXPECT_VEC3_NEAR(a.specular_tinted, 0.2 * sa, 0.1 * sa, 0.05 * sa, 1e-12);
  EXPECT_VEC3_NEAR(a.ambient_untinted(), 0.03 * ea, 0.03 * ea, 0.03 * ea, 1e-12);  // 0.04 x 0.75 E
  EXPECT_NEAR(a.shininess, 30.0, 1e-9);
  EXPECT_EQ(a.specular_model, SpecularModel::Blinn);
  EXPECT_TRUE(a.lit);

  const Material& b = s.materials[1];
  const double sb = documented_lobe_scale(0.8, 2.8828125), eb = documented_lobe_albedo(0.8);
  EXPECT_VEC3_NEAR(b.diffuse, 0, 0, 0, 1e-12);
  EXPECT_VEC3_NEAR(b.specular, 0.5 * sb, 0.6 * sb, 0.7 * sb, 1e-12);
  EXPECT_VEC3_NEAR(b.ambient, 0.5 * eb, 0.6 * eb, 0.7 * eb, 1e-12);
  EXPECT_VEC3_NEAR(b.specular_tinted, 0.5 * sb, 0.6 * sb, 0.7 * sb, 1e-12);  // a metal: all of it
  EXPECT_NEAR(b.shininess, 2.8828125, 1e-9);

  const double s1 = documented_lobe_scale(1.0, 0.0), e1 = documented_lobe_albedo(1.0);
  EXPECT_DOUBLE_EQ(s.materials[2].shininess, 0.0);
  EXPECT_VEC3_NEAR(s.materials[2].diffuse, 0.96, 0.96, 0.96, 1e-12);
  EXPECT_VEC3_NEAR(s.materials[2].specular, 0.04 * s1, 0.04 * s1, 0.04 * s1, 1e-12);
  EXPECT_DOUBLE_EQ(s.materials[3].shininess, 1e6);
  EXPECT_DOUBLE_EQ(s.materials[4].shininess, 1e6);
  // A mirror's lobe: scale (n + 2)/8 (its own albedo and E are 1 to 1e-6).
  EXPECT_NEAR(s.materials[4].specular.x / 0.04, (1e6 + 2.0) / 8.0, 1.0);

  const Material& d = s.materials[5];
  EXPECT_VEC3_NEAR(d.ambient, e1, e1, e1, 1e-12);  // ~0.307: white rough metal reflects 31% head on
  EXPECT_VEC3_NEAR(d.diffuse, 0, 0, 0, 1e-12);
  EXPECT_VEC3_NEAR(d.specular, s1, s1, s1, 1e-12);  // 0.25 x 0.307 / 0.5
  EXPECT_DOUBLE_EQ(d.shininess, 0.0);
  // And the built-in default material is the same mapping.
  const Material def = default_material();
  EXPECT_VEC3_NEAR(def.diffuse, 0, 0, 0, 1e-12);
  EXPECT_VEC3_NEAR(def.specular, s1, s1, s1, 1e-12);
  EXPECT_VEC3_NEAR(def.ambient, e1, e1, e1, 1e-12);
  EXPECT_VEC3_NEAR(def.specular_tinted, s1, s1, s1, 1e-12);
  EXPECT_DOUBLE_EQ(def.shininess, 0.0);
}

TEST_F(LoaderConventions, EmissiveFactorTimesStrength) {
  GltfWriter w;
  w.add_material({{"emissiveFactor", {0.5, 0.25, 1.0}},
                  {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}}}});
  w.add_material({{"emissiveFactor", {0.5, 0.25, 1.0}}});
  w.json()["extensionsUsed"].push_back("KHR_materials_emissive_strength");
  w.add_node({{"mesh", w.add_mesh(triangle(), 0)}});
  Scene s = load(w);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_VEC3_NEAR(s.materials[0].emission, 2.0, 1.0, 4.0, 1e-12);
  EXPECT_VEC3_NEAR(s.materials[1].emission, 0.5, 0.25, 1.0, 1e-12);
}

TEST_F(LoaderConventions, LightsFromNodeTransforms) {
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(triangle(), -1)}});
  const double h = std::sqrt(0.5);
  // Spot: colour (1, 0.5, 0.25) x 2; node rotated +90 degrees about X and translated (1, 2, 3).
  // R_x(90) takes local -Z = (0, 0, -1) to (0, -(-1)*sin90, -cos90) = (0, 1, 0).
  int spot = w.add_light({{"type", "spot"},
                          {"color", {1.0, 0.5, 0.25}},
                          {"intensity", 2.0},
                          {"range", 10.0},
                          {"spot", {{"innerConeAngle", 0.1}, {"outerConeAngle", 0.5}}},
                          {"extras", {{"attenuation", {1.0, 0.5, 0.25}}, {"spotExponent", 8.0}}}});
  w.add_node({{"rotation", {h, 0.0, 0.0, h}},
              {"translation", {1.0, 2.0, 3.0}},
              {"extensions", {{"KHR_lights_punctual", {{"light", spot}}}}}});
  // Point light on a child node: parent translated (0, 0, 5), child (1, 0, 0). No colour: white.
  int point = w.add_light({{"type", "point"}, {"intensity", 3.0}});
  w.json()["nodes"].push_back({{"translation", {1.0, 0.0, 0.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", point}}}}}});
  const int child = int(w.json()["nodes"].size()) - 1;
  w.add_node({{"translation", {0.0, 0.0, 5.0}}, {"children", {child}}});
  // Directional on a node rotated -90 degrees about Y. R_y(t): x' = x cos t + z sin t,
  // z' = -x sin t + z cos t; t = -90: x' = -z, z' = x, so local -Z = (0,0,-1) -> (1, 0, 0).
  int sun = w.add_light({{"type", "directional"}, {"color", {0.2, 0.4, 0.6}}, {"intensity", 0.5}});
  w.add_node({{"rotation", {0.0, -h, 0.0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", sun}}}}}});
  w.set_scene_extras({{"ambient", {0.1, 0.2, 0.3}}});
  Scene s = load(w);

  EXPECT_VEC3_NEAR(s.ambient, 0.1, 0.2, 0.3, 1e-12);
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, LightType::Spot);
  EXPECT_VEC3_NEAR(l.intensity, 2.0, 1.0, 0.5, 1e-12);
  EXPECT_VEC3_NEAR(l.position, 1, 2, 3, 1e-12);
  EXPECT_VEC3_NEAR(l.direction, 0, 1, 0, 1e-9);
  EXPECT_TRUE(l.custom_attenuation);
  EXPECT_VEC3_NEAR(l.attenuation, 1.0, 0.5, 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(l.range, 10.0);
  EXPECT_DOUBLE_EQ(l.inner_cone_angle, 0.1);
  EXPECT_DOUBLE_EQ(l.outer_cone_angle, 0.5);
  ASSERT_TRUE(l.spot_exponent.has_value());
  EXPECT_DOUBLE_EQ(*l.spot_exponent, 8.0);

  // Scene-tree order: scene nodes are [0 mesh, 1 spot, 3 parent->2 point, 4 sun].
  const Light& p = s.lights[1];
  EXPECT_EQ(p.type, LightType::Point);
  EXPECT_VEC3_NEAR(p.intensity, 3, 3, 3, 1e-12);
  EXPECT_VEC3_NEAR(p.position, 1, 0, 5, 1e-12);
  EXPECT_FALSE(p.custom_attenuation);
  EXPECT_DOUBLE_EQ(p.range, 0.0);
  EXPECT_FALSE(p.spot_exponent.has_value());

  const Light& d = s.lights[2];
  EXPECT_EQ(d.type, LightType::Directional);
  EXPECT_VEC3_NEAR(d.intensity, 0.1, 0.2, 0.3, 1e-12);
  EXPECT_VEC3_NEAR(d.direction, 1, 0, 0, 1e-9);
}

TEST_F(LoaderConventions, GeneratedNormalsAreTheNormalisedSumOfFaceNormals) {
  // Two unshared triangles of equal area folded along the Y axis:
  //   A (0,0,0) (1,0,0) (0,1,0): face normal (0,0,1)
  //   B (0,0,0) (0,1,0) (0,0,1): face normal (1,0,0)
  // Vertices at (0,0,0) and (0,1,0) belong to both: (1,0,1)/sqrt 2. The others keep their face's.
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 1, 2, 3, 4, 5};
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  Scene s = load(w);
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  EXPECT_TRUE(p.generated_normals);
  ASSERT_EQ(p.normals.size(), 6u);
  const double r = std::sqrt(0.5);
  EXPECT_VEC3_NEAR(p.normals[0], r, 0, r, 1e-6);
  EXPECT_VEC3_NEAR(p.normals[3], r, 0, r, 1e-6);
  EXPECT_VEC3_NEAR(p.normals[2], r, 0, r, 1e-6);
  EXPECT_VEC3_NEAR(p.normals[4], r, 0, r, 1e-6);
  EXPECT_VEC3_NEAR(p.normals[1], 0, 0, 1, 1e-6);
  EXPECT_VEC3_NEAR(p.normals[5], 1, 0, 0, 1e-6);
  EXPECT_TRUE(s.warnings.empty());
}

TEST_F(LoaderConventions, UnusableFileNormalsAreReplacedWithAWarning) {
  TestMesh m = triangle();
  m.normals[0] = {0, 0, 0};
  m.normals[1] = {std::nanf(""), 0, 1};
  m.normals[2] = {0, 0, 2};  // usable, just not unit: normalised
  GltfWriter w;
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  Scene s = load(w);
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  EXPECT_FALSE(p.generated_normals);
  for (size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_VEC3_NEAR(p.normals[i], 0, 0, 1, 1e-6);
  }
  ASSERT_FALSE(s.warnings.empty());
  bool named = false;
  for (const std::string& line : s.warnings) {
    EXPECT_EQ(line.find('\n'), std::string::npos);
    named |= line.find("meshes[0].primitives[0]") != std::string::npos;
  }
  EXPECT_TRUE(named) << s.warnings[0];
}

TEST_F(LoaderConventions, MirroringNodeKeepsTrianglesCounterClockwise) {
  GltfWriter w;
  int mesh = w.add_mesh(triangle(), -1);
  w.add_node({{"mesh", mesh}, {"scale", {-1.0, 1.0, 1.0}}});             // det < 0
  w.add_node({{"mesh", mesh}, {"scale", {-1.0, -1.0, -1.0}}});           // det < 0, normal flips
  w.add_node({{"mesh", mesh}, {"scale", {2.0, 1.0, 1.0}}});              // det > 0 control
  Scene s = load(w);
  ASSERT_EQ(s.primitives.size(), 3u);
  const double expected_z[3] = {1.0, -1.0, 1.0};  // the transformed file normal (0,0,1)
  for (size_t k = 0; k < 3; ++k) {
    const Primitive& p = s.primitives[k];
    SCOPED_TRACE(k);
    ASSERT_EQ(p.triangle_count(), 1u);
    EXPECT_VEC3_NEAR(p.normals[0], 0, 0, expected_z[k], 1e-6);
    const glm::dvec3 f = face_normal(p, 0);
    EXPECT_GT(glm::dot(f, glm::dvec3(p.normals[0])), 0.99) << "winding disagrees with the transformed normal";
  }
}

TEST_F(LoaderConventions, StripsAndFansBecomeTriangles) {
  GltfWriter w;
  TestMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2, 3};
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  w.add_node({{"mesh", w.add_mesh(m, -1)}});
  w.json()["meshes"][0]["primitives"][0]["mode"] = 5;  // strip: (0,1,2), (2,1,3)
  w.json()["meshes"][1]["primitives"][0]["mode"] = 6;  // fan: (0,1,2), (0,2,3)
  Scene s = load(w);
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].triangle_count(), 2u);
  EXPECT_EQ(s.primitives[1].triangle_count(), 2u);
  for (size_t t = 0; t < 2; ++t) EXPECT_GT(face_normal(s.primitives[0], t).z, 0.99) << "strip triangle " << t;
}

TEST_F(LoaderConventions, SceneSelection) {
  GltfWriter w;
  int mesh = w.add_mesh(triangle(), -1);
  w.add_node({{"mesh", mesh}});
  w.json()["nodes"].push_back({{"mesh", mesh}, {"translation", {0.0, 0.0, 7.0}}});
  w.json()["scenes"].push_back({{"nodes", {1}}, {"extras", {{"ambient", {0.5, 0.5, 0.5}}}}});
  const std::string path = w.write(dir_ + "/scenes.gltf");

  Scene def = load_gltf(path);  // "scene": 0
  ASSERT_EQ(def.primitives.size(), 1u);
  EXPECT_NEAR(def.primitives[0].positions[0].z, 0.0, kEps);
  EXPECT_VEC3_NEAR(def.ambient, 0, 0, 0, 0);

  LoadOptions o;
  o.scene = 1;
  Scene second = load_gltf(path, o);
  ASSERT_EQ(second.primitives.size(), 1u);
  EXPECT_NEAR(second.primitives[0].positions[0].z, 7.0, kEps);
  EXPECT_VEC3_NEAR(second.ambient, 0.5, 0.5, 0.5, 1e-12);

  o.scene = 2;
  auto e = load_error(path, o);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind(), ErrorKind::Usage) << e->what();

  // The file's default scene is honoured when it is not 0.
  patch(path, [](json& d) { d["scene"] = 1; });
  Scene dflt = load_gltf(path);
  ASSERT_EQ(dflt.primitives.size(), 1u);
  EXPECT_NEAR(dflt.primitives[0].positions[0].z, 7.0, kEps);
}

}  // namespace
}  // namespace vkphong
