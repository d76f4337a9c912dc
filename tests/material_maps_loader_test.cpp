// Loading the material maps from the shipped assets: which maps, which
// coordinate sets, which encodings, and that none is ignored with a warning.
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "scene/gltf_loader.h"

namespace vkphong {
namespace {

std::optional<std::string> asset(const std::string& rel) {
  const auto root = test::assets_dir();
  if (!root) return std::nullopt;
  const std::string path = *root + "/" + rel;
  if (!std::ifstream(path)) return std::nullopt;
  return path;
}

#define ASSET_OR_SKIP(var, rel)                                                           \
  const auto var = asset(rel);                                                            \
  if (!var) GTEST_SKIP() << rel << " not found (VKPHONG_ASSETS or <repo>/../shared/assets)"

void expect_no_map_warning(const Scene& s) {
  for (const std::string& w : s.warnings) {
    EXPECT_EQ(w.find("map"), std::string::npos) << w;
    EXPECT_EQ(w.find("TEXCOORD"), std::string::npos) << w;
  }
}

TEST(MaterialMapsLoader, WaterBottleHasEveryMapInBothWorkflows) {
  ASSET_OR_SKIP(path, "../assets-next/WaterBottle-SpecGlossVsMetalRough/SpecGlossVsMetalRough.gltf");
  Scene s = load_gltf(*path);
  ASSERT_EQ(s.materials.size(), 4u);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  const Material& sg = s.materials[0];
  const Material& mr = s.materials[1];
  EXPECT_EQ(sg.texel_model, TexelModel::SpecularGlossiness);
  EXPECT_EQ(mr.texel_model, TexelModel::MetallicRoughness);
  for (const Material* m : {&sg, &mr})
    for (int slot = 0; slot < kMapSlotCount; ++slot) EXPECT_TRUE(m->maps[slot].present()) << m->name << " slot " << slot;
  // Data maps are linear, colour maps sRGB (specularGlossinessTexture's rgb is colour).
  EXPECT_FALSE(s.textures[size_t(mr.map(MapSlot::Params).texture)].srgb);
  EXPECT_FALSE(s.textures[size_t(mr.map(MapSlot::Normal).texture)].srgb);
  EXPECT_FALSE(s.textures[size_t(mr.map(MapSlot::Occlusion).texture)].srgb);
  EXPECT_TRUE(s.textures[size_t(sg.map(MapSlot::Params).texture)].srgb);
  EXPECT_TRUE(s.textures[size_t(mr.map(MapSlot::Emissive).texture)].srgb);
  EXPECT_TRUE(s.textures[size_t(mr.map(MapSlot::Base).texture)].srgb);
  // The bottles carry TANGENT; the labels (no normal map) get none.
  for (const Primitive& p : s.primitives) {
    const bool mapped = s.materials[p.material].has_map(MapSlot::Normal);
    EXPECT_EQ(p.tangents.size(), mapped ? p.positions.size() : 0u) << p.name;
    EXPECT_EQ(p.texcoords[0].size(), p.positions.size()) << p.name;
    EXPECT_TRUE(p.texcoords[1].empty()) << p.name;
  }
}

TEST(MaterialMapsLoader, MultiUvTestReadsTheEmissiveMapFromTexcoord1) {
  ASSET_OR_SKIP(path, "khronos/MultiUVTest/MultiUVTest.gltf");
  Scene s = load_gltf(*path);
  expect_no_map_warning(s);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.map(MapSlot::Base).texcoord, 0);
  EXPECT_EQ(m.map(MapSlot::Emissive).texcoord, 1);
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(s.primitives[0].texcoords[0].size(), s.primitives[0].positions.size());
  EXPECT_EQ(s.primitives[0].texcoords[1].size(), s.primitives[0].positions.size());
  EXPECT_NE(s.primitives[0].texcoords[0], s.primitives[0].texcoords[1]);
}

// A map on TEXCOORD_2 is the one kind vkphong does not read: one warning naming it, the map dropped.
TEST(MaterialMapsLoader, AMapOnATexcoordPastOneIsDroppedWithOneWarning) {
  ASSET_OR_SKIP(path, "khronos/MultiUVTest/MultiUVTest.gltf");
  std::ifstream in(*path);
  nlohmann::json doc = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  doc["materials"][0]["emissiveTexture"]["texCoord"] = 2;
  const std::string text = doc.dump();
  const std::string dir = path->substr(0, path->find_last_of('/'));
  Scene s = load_gltf_from_memory(std::vector<unsigned char>(text.begin(), text.end()), "multiuv.gltf", dir);
  EXPECT_FALSE(s.materials[0].has_map(MapSlot::Emissive));
  int warnings = 0;
  for (const std::string& w : s.warnings) warnings += w.find("TEXCOORD_2") != std::string::npos;
  EXPECT_EQ(warnings, 1);
}

TEST(MaterialMapsLoader, ShippedAssetsWarnAboutNoMap) {
  int loaded = 0;
  for (const char* rel : {"khronos/CesiumMilkTruck/CesiumMilkTruck.gltf", "khronos/TextureSettingsTest/TextureSettingsTest.gltf",
                          "khronos/VertexColorTest/VertexColorTest.gltf", "khronos/BoxTextured/BoxTextured.gltf",
                          "tinygltf/Cube-texture-ext/Cube-textransform.gltf", "tinygltf/Cube/Cube.gltf"}) {
    const auto path = asset(rel);
    if (!path) continue;
    expect_no_map_warning(load_gltf(*path));
    ++loaded;
  }
  if (!loaded) GTEST_SKIP() << "assets not found";
}

}  // namespace
}  // namespace vkphong
