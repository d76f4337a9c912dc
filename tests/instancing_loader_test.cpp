// EXT_mesh_gpu_instancing in the loader: the instance matrices (node world x
// T x R x S), mirrored instances split off with their winding reversed, the
// bounds over every instance, and one clear error per malformed attribute.
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "gltf_writer.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

// A triangle under a node translated by (10, 0, 0) with `attributes` for its
// instances; `edit` may break the file.
std::string instanced_file(const std::string& name, const std::vector<float>& t, const std::vector<float>& s,
                           const std::function<void(json&)>& edit = nullptr) {
  GltfWriter w;
  const int mesh = w.add_mesh({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, {0, 1, 2}}, -1);
  const json attributes = {{"TRANSLATION", w.add_float_accessor(t, 3)}, {"SCALE", w.add_float_accessor(s, 3)}};
  w.add_node({{"mesh", mesh}, {"translation", {10.0, 0.0, 0.0}},
              {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", attributes}}}}}});
  w.json()["extensionsUsed"].push_back("EXT_mesh_gpu_instancing");
  if (edit) edit(w.json());
  static const std::string dir = make_temp_dir("instancing_loader");
  return w.write(dir + "/" + name);
}

std::string error_of(const std::string& path) {
  try {
    load_gltf(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(InstancingLoader, InstancesAreNodeWorldTimesTheirTrs) {
  const Scene s = load_gltf(instanced_file("ok.gltf", {0, 0, 0, 1, 2, 3}, {1, 1, 1, 2, 2, 2}));
  ASSERT_EQ(s.primitives.size(), 1u);
  const Primitive& p = s.primitives[0];
  ASSERT_EQ(p.instances.size(), 2u);
  EXPECT_EQ(p.positions[1], glm::vec3(1, 0, 0)) << "instanced vertices stay in the mesh's space";
  const glm::dvec4 v = p.instances[1] * glm::dvec4(1, 0, 0, 1);  // 10 + 1 + 2 x 1
  EXPECT_EQ(v, glm::dvec4(13, 2, 3, 1));
  EXPECT_EQ(s.bounds_max, glm::dvec3(13, 4, 3));
  EXPECT_EQ(s.bounds_min, glm::dvec3(10, 0, 0));
  EXPECT_EQ(s.instance_count(), 2u);
  EXPECT_EQ(s.triangle_count(), 2u);
  // `vkphong info --json` counts them, and the pipelines read the instance buffer.
  const json info = json::parse(to_json(analyse(s, {}), s));
  EXPECT_EQ(info["instancing"]["primitives"], 1);
  EXPECT_EQ(info["instancing"]["instances"], 2);
  EXPECT_EQ(info["triangles"], 2);
  EXPECT_EQ(info["pipelines"][0]["specialization"]["instancing"], 1);
}

TEST(InstancingLoader, MirroredInstancesAreASecondDrawWithTheWindingReversed) {
  const Scene s = load_gltf(instanced_file("mirror.gltf", {0, 0, 0, 5, 0, 0, 9, 0, 0}, {1, 1, 1, -1, 1, 1, 1, 1, 1}));
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].instances.size(), 2u);
  EXPECT_EQ(s.primitives[1].instances.size(), 1u);
  EXPECT_EQ(s.primitives[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(s.primitives[1].indices, (std::vector<uint32_t>{0, 2, 1}));
}

TEST(InstancingLoader, MalformedAttributesAreOneClearError) {
  EXPECT_NE(error_of(instanced_file("count.gltf", {0, 0, 0, 1, 1, 1}, {1, 1, 1})).find("counts differ"),
            std::string::npos);
  EXPECT_NE(error_of(instanced_file("type.gltf", {0, 0, 0}, {1, 1, 1}, [](json& d) {
              d["accessors"][d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"]
                                 .get<size_t>()]["type"] = "VEC4";
            })).find("expected VEC3"),
            std::string::npos);
  const std::string e = error_of(instanced_file("int.gltf", {0, 0, 0}, {1, 1, 1}, [](json& d) {
    d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["ROTATION"] =
        d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"];
  }));
  EXPECT_NE(e.find("(ROTATION): expected VEC4"), std::string::npos) << e;
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_NE(error_of(instanced_file("inf.gltf", {0, inf, 0}, {1, 1, 1})).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(instanced_file("none.gltf", {0, 0, 0}, {1, 1, 1}, [](json& d) {
              d["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = json::object();
            })).find("EXT_mesh_gpu_instancing"),
            std::string::npos);
}

}  // namespace
}  // namespace vkphong::test
