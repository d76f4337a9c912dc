// `vkphong info --json` is built with nlohmann_json: a material name is the
// user's text, so a quote, a backslash or a control character in it must come
// out escaped (it came out raw, invalid JSON, when the text was written by hand).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "requirements/requirements.h"

namespace vkphong {
namespace {

TEST(InfoJson, MaterialNamesWithControlCharactersStayValidJson) {
  const std::string name = std::string("tab\there \"quoted\" back\\slash bell\x07 nul") + '\0' + "end";
  Scene scene;
  Material m;
  m.name = name;
  scene.materials.push_back(m);
  Primitive p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  p.indices = {0, 1, 2};
  p.material = 0;
  scene.primitives.push_back(p);
  const std::string text = to_json(analyse(scene, RenderSettings{}), scene);
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(text)) << text;
  ASSERT_EQ(j["pipelines"].size(), 1u);
  const std::string reason = j["pipelines"][0]["reason"];
  EXPECT_NE(reason.find("\"" + name + "\""), std::string::npos) << reason;
  EXPECT_EQ(j["triangles"], 1);
}

}  // namespace
}  // namespace vkphong
