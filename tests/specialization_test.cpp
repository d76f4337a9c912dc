// Scene-driven specialisation (renderer/requirements) and the pipeline cache:
// the analysis finds exactly what a scene uses, the specialised pipelines give
// the same image as the --uber ones, only the needed pipelines are built, and
// a bad cache file is ignored with a warning.
#include <cmath>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include <zlib.h>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "frame/frame_renderer.h"
#include "plane_scene.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "shading/pipeline_cache.h"
#include "shading/specialization_info.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

json at(double x, double y, double z) { return {{"translation", {x, y, z}}}; }

PlaneSetup lambert_scene() {
  PlaneSetup s;
  s.material = common_material("LAMBERT", {0, 0, 0}, {0.8f, 0.6f, 0.4f}, {0, 0, 0}, 1.0);
  s.lights.push_back({{{"type", "directional"}, {"intensity", 1.0}}, json::object()});
  return s;
}

PlaneSetup mixed_scene() {
  PlaneSetup s;
  s.material = common_material("BLINN", {0.1f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, {0.4f, 0.4f, 0.4f}, 30.0,
                               {{"kt", 0.3}, {"nt", 4.0}, {"eta", {1.0, 1.02}}, {"specularWeight", "schlick"}});
  s.material["doubleSided"] = true;
  s.ambient = {0.2, 0.2, 0.2};
  s.lights.push_back({{{"type", "point"}, {"intensity", 2.0}, {"range", 5.0}}, at(0.3, 0.2, 1.0)});
  s.lights.push_back({{{"type", "point"}, {"intensity", 1.0}}, at(-0.3, 0.2, 1.0)});
  s.lights.push_back({{{"type", "spot"}, {"intensity", 3.0}, {"spot", {{"outerConeAngle", 0.6}}},
                       {"extras", {{"spotExponent", 10.0}, {"attenuation", {1.0, 0.1, 0.0}}}}},
                      at(0.0, -0.3, 1.5)});
  s.lights.push_back({{{"type", "directional"}, {"intensity", 0.3}}, json::object()});
  s.lights.push_back({{{"type", "point"}, {"intensity", 20.0}}, at(0.0, 0.0, -5.0)});
  return s;
}

Scene load(const PlaneSetup& s, const std::string& name) {
  static const std::string dir = make_temp_dir("specialization");
  return load_gltf(write_plane_scene(s, dir + "/" + name + ".gltf"));
}

TEST(Requirements, LambertOnlySceneNeedsOnlyDiffuseFromOneDirectionalLight) {
  SceneRequirements r = analyse(load(lambert_scene(), "lambert"), {});
  EXPECT_EQ(r.lights_of(LightType::Directional), 1u);
  EXPECT_EQ(r.lights_of(LightType::Point) + r.lights_of(LightType::Spot), 0u);
  EXPECT_FALSE(r.inverse_square || r.range_window || r.custom_attenuation || r.smooth_spot || r.warn_spot);
  EXPECT_FALSE(r.phong_specular || r.blinn_specular || r.schlick || r.transmission || r.double_sided);
  const Specialization s = r.specialization();
  EXPECT_FALSE(s.uber);
  EXPECT_FALSE(s.specular);
  ASSERT_EQ(r.pipeline_variants().size(), 1u);
  EXPECT_EQ(r.pipeline_variants()[0].model, ShadingModel::Phong);
}

// The table of constants (shading/specialization.h), which generates the
// shaders' declarations and the host's map entries: ids unique and dense from
// 0, names unique, the light types' rows as kLightTypes names them.
TEST(Specialization, ConstantIdsAreDenseAndUnique) {
  const std::vector<SpecConstant>& all = spec_constants();
  ASSERT_EQ(all.size(), std::size(kSpecConstants) + kLightTypeCount + kMapSlotCount);
  std::set<std::string> names;
  for (size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].id, i) << all[i].name << ": ids leave no gap and none is taken twice";
    EXPECT_TRUE(names.insert(glsl_name(all[i].name)).second) << all[i].name;
    EXPECT_LT(all[i].id, gpu::kBakedFirstId) << all[i].name << " would overlap the baked values";
  }
  for (const LightTypeInfo& t : kLightTypes) {
    EXPECT_EQ(glsl_name(all[t.count_constant_id].name), t.glsl_count) << t.name;
    EXPECT_TRUE(all[t.count_constant_id].is_count()) << t.name;
  }
  EXPECT_EQ(glsl_name("param_maps"), "kParamMaps");
}

// Every constant is read by some shader: a constant nothing reads is dead (its
// row and field go), one a shader reads under another name fails its compile.
// A map's constant is read through has_map(m, kMap<Slot>) (the generated
// VKPHONG_MAP_IN_USE): its slot must be read.
TEST(Specialization, EveryConstantIsReadByAShader) {
  std::string code;  // shaders/ without comments
  for (const std::filesystem::directory_entry& f : std::filesystem::directory_iterator(VKPHONG_SOURCE_DIR "/shaders")) {
    std::ifstream in(f.path());
    for (std::string line; std::getline(in, line);) code += line.substr(0, line.find("//")) + "\n";
  }
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const SpecConstant& c : spec_constants()) {
    const std::string name = c.source == SpecConstant::Source::Map
                                 ? "kMap" + glsl_name(kMapSlots[c.index].key).substr(1)
                                 : glsl_name(c.name);
    bool read = false;
    for (size_t at = code.find(name); at != std::string::npos && !read; at = code.find(name, at + 1))
      read = (at == 0 || !word_char(code[at - 1])) && !word_char(code[at + name.size()]);
    EXPECT_TRUE(read) << name << " (constant_id " << c.id << ") is read by no shader in shaders/";
  }
}

// The map entries Vulkan gets: every constant at its id, one dword each, in
// order, the values those of constants(); then the baked values from kBakedFirstId.
TEST(Specialization, MapEntriesFollowTheTable) {
  Specialization s;
  s.lights = {2, 0, 5};
  s.schlick = false;
  s.baked_values = {7, 8};
  const SpecializationInfo info(s);
  const VkSpecializationInfo* v = info.get();
  const std::vector<Specialization::Constant> constants = s.constants();
  ASSERT_EQ(v->mapEntryCount, constants.size() + 2);
  ASSERT_EQ(v->dataSize, v->mapEntryCount * sizeof(uint32_t));
  const uint32_t* data = static_cast<const uint32_t*>(v->pData);
  for (uint32_t i = 0; i < v->mapEntryCount; ++i) {
    EXPECT_EQ(v->pMapEntries[i].offset, i * sizeof(uint32_t));
    EXPECT_EQ(v->pMapEntries[i].size, sizeof(uint32_t));
    if (i < constants.size()) {
      EXPECT_EQ(v->pMapEntries[i].constantID, constants[i].id);
      EXPECT_EQ(data[i], constants[i].value) << constants[i].name;
    }
  }
  EXPECT_EQ(v->pMapEntries[constants.size()].constantID, gpu::kBakedFirstId);
  EXPECT_EQ(data[constants.size() + 1], 8u);
  EXPECT_EQ(data[size_t(light_type_info(LightType::Spot).count_constant_id)], 5u);
  for (size_t i = 0; i < constants.size(); ++i)
    if (constants[i].name == "schlick") {
      EXPECT_EQ(data[i], 0u);
    }
}

TEST(Requirements, MixedSceneNeedsEveryTermItUses) {
  SceneRequirements r = analyse(load(mixed_scene(), "mixed"), {});
  EXPECT_EQ(r.lights_of(LightType::Directional), 1u);
  EXPECT_EQ(r.lights_of(LightType::Point), 3u);
  EXPECT_EQ(r.lights_of(LightType::Spot), 1u);
  EXPECT_TRUE(r.inverse_square);
  EXPECT_TRUE(r.range_window);
  EXPECT_TRUE(r.custom_attenuation);
  EXPECT_TRUE(r.warn_spot);
  EXPECT_FALSE(r.smooth_spot);
  EXPECT_TRUE(r.blinn_specular);
  EXPECT_FALSE(r.phong_specular);
  EXPECT_TRUE(r.schlick && r.transmission && r.double_sided && r.ambient);
  // --specular phong changes which highlight is used; --shading picks the models.
  RenderSettings settings;
  settings.specular = SpecularModel::Phong;
  settings.shading = ShadingModel::Gouraud;
  SceneRequirements o = analyse(load(mixed_scene(), "mixed2"), settings);
  EXPECT_TRUE(o.phong_specular);
  EXPECT_FALSE(o.blinn_specular);
  ASSERT_EQ(o.shading_models.size(), 1u);
  EXPECT_EQ(o.shading_models[0], ShadingModel::Gouraud);
  settings.uber = true;
  EXPECT_TRUE(analyse(load(mixed_scene(), "mixed3"), settings).specialization().uber);
}

TEST(Requirements, ShippedScenesBuildOnlyTheirModels) {
  const std::string root = VKPHONG_SOURCE_DIR;
  EXPECT_EQ(analyse(load_gltf(root + "/scenes/default.gltf"), {}).pipeline_variants().size(), 1u);
  SceneRequirements compare = analyse(load_gltf(root + "/scenes/shading_compare.gltf"), {});
  ASSERT_EQ(compare.shading_models.size(), 3u);
  EXPECT_NE(to_json(compare, load_gltf(root + "/scenes/shading_compare.gltf")).find("\"extras.shading"),
            std::string::npos);
}

class SpecializationTest : public DeviceTest {};

TEST_F(SpecializationTest, SpecialisedAndUberPipelinesGiveTheSameImage) {
  for (const PlaneSetup& s : {lambert_scene(), mixed_scene()}) {
    Scene scene = load(s, "same");
    for (ShadingModel m : kAllShadingModels) {
      RenderSettings settings;
      settings.width = s.width;
      settings.height = s.height;
      settings.shading = m;
      settings.aov = true;
      settings.light_cull_error = 0.0;  // the specialised Phong's tile lists leave nothing out (uber has none)
      const Image specialised = render(scene, settings).image;
      settings.uber = true;
      const Image uber = render(scene, settings).image;
      ASSERT_EQ(specialised.pixels.size(), uber.pixels.size());
      double worst = 0.0;
      for (size_t i = 0; i < uber.pixels.size(); ++i)
        worst = std::max(worst, std::abs(double(specialised.pixels[i]) - uber.pixels[i]) /
                                    std::max(1e-3, std::abs(double(uber.pixels[i]))));
      // The lights are summed in another order (by type): rounding only.
      EXPECT_LT(worst, 1e-5) << to_string(m);
    }
  }
  // Two scenes x each model specialised (each scene its own constants), and
  // one --uber pipeline per model that both scenes share, each built once.
  EXPECT_EQ(renderer_->pipelines_created(), 3 * kShadingModelCount);
}

// A render builds the pipelines of SceneRequirements::pipeline_variants(), the
// list `vkphong info` prints, and no other: each shipped scene under its own
// models and under reduced-normals (its forward fallbacks), with and without a
// BLEND material (one pipeline more, reduced-normals' is Phong's program). A
// draw without a pipeline in the list fails the render.
TEST_F(SpecializationTest, RenderBuildsExactlyThePipelinesInfoLists) {
  for (const char* name : {"default.gltf", "every_term.gltf", "lambert.gltf", "shading_compare.gltf"}) {
    Scene scene = load_gltf(std::string(VKPHONG_SOURCE_DIR) + "/scenes/" + name);
    for (bool blend : {false, true}) {
      if (blend) scene.materials[scene.primitives[0].material].alpha_mode = AlphaMode::Blend;
      for (std::optional<ShadingModel> shading : {std::optional<ShadingModel>(), std::optional(ShadingModel::ReducedNormals)}) {
        RenderSettings settings;
        settings.width = 32;
        settings.height = 24;
        settings.shading = shading;
        const SceneRequirements r = analyse(scene, settings);
        FrameRenderer fresh(*ctx_);
        EXPECT_EQ(size_t(fresh.render(scene, settings).pipelines_created), r.pipeline_variants().size())
            << name << (blend ? " with BLEND" : "") << " --shading " << (shading ? to_string(*shading) : "(scene's)");
        size_t expected = 0;  // one per draw group, or one per material where the pipelines bake theirs
        for (const SceneRequirements::DrawGroup& g : r.draws)
          expected += r.specialization().baked_constants && shading_model_info(g.model).baked_constants
                          ? g.materials.size() : 1;
        EXPECT_EQ(expected, r.pipeline_variants().size());
      }
    }
  }
}

// --aov with an environment draws a second frame (frame/environment_layers.h):
// info lists its pipelines too, each the first frame's with environment_layers on.
TEST_F(SpecializationTest, AovWithAnEnvironmentBuildsTheListedSecondFrame) {
  Scene scene = load_gltf(std::string(VKPHONG_SOURCE_DIR) + "/scenes/default.gltf");
  RenderSettings settings;
  settings.width = 32;
  settings.height = 24;
  settings.aov = true;
  settings.environment = std::make_shared<const EnvironmentMap>(neutral_environment(16));
  const SceneRequirements r = analyse(scene, settings);
  const std::vector<PipelineVariant> listed = r.render_pipeline_variants();
  ASSERT_EQ(listed.size(), 2 * r.pipeline_variants().size());
  for (size_t i = 0; i < listed.size(); ++i)
    EXPECT_EQ(listed[i].specialization.environment_layers, i >= r.pipeline_variants().size()) << i;
  FrameRenderer fresh(*ctx_);
  EXPECT_EQ(size_t(fresh.render(scene, settings).pipelines_created), listed.size());
}

TEST_F(SpecializationTest, PipelineCacheFileIsValidatedAndRebuilt) {
  const std::string dir = make_temp_dir("cache");
  const std::string path = dir + "/pipelines.bin";
  std::vector<std::string> warnings;
  {  // no file yet: an empty cache, no warning; saving writes one
    PipelineCache cache(*ctx_, path, &warnings);
    EXPECT_FALSE(cache.loaded());
    cache.save(&warnings);
  }
  EXPECT_TRUE(warnings.empty());
  ASSERT_TRUE(std::filesystem::exists(path));
  {
    PipelineCache cache(*ctx_, path, &warnings);
    EXPECT_TRUE(cache.loaded());
    EXPECT_TRUE(warnings.empty());
  }
  auto bytes = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::vector<char> good = bytes();
  auto write = [&](const std::vector<char>& b) { std::ofstream(path, std::ios::binary).write(b.data(), b.size()); };
  struct Damage { const char* what; std::vector<char> file; };
  std::vector<char> flipped = good;
  flipped.back() ^= 0x5a;
  std::vector<char> foreign = good;
  foreign[20 + 16] ^= 0x01;  // the driver's pipelineCacheUUID, with our checksum fixed below
  {
    // Recompute our CRC so only the device check can catch it.
    std::vector<unsigned char> payload(foreign.begin() + 20, foreign.end());
    uint32_t sum = uint32_t(crc32(0L, payload.data(), uInt(payload.size())));
    std::memcpy(foreign.data() + 16, &sum, 4);
  }
  const Damage damages[] = {{"truncated", std::vector<char>(good.begin(), good.begin() + good.size() / 2)},
                            {"corrupt", flipped},
                            {"another device", foreign},
                            {"garbage", std::vector<char>(100, 'x')},
                            {"empty", {}}};
  for (const Damage& d : damages) {
    write(d.file);
    warnings.clear();
    PipelineCache cache(*ctx_, path, &warnings);
    EXPECT_FALSE(cache.loaded()) << d.what;
    EXPECT_EQ(warnings.size(), 1u) << d.what;
    cache.save(&warnings);  // rebuilt: valid again afterwards
    std::vector<std::string> again;
    PipelineCache reread(*ctx_, path, &again);
    EXPECT_TRUE(reread.loaded()) << d.what;
    EXPECT_TRUE(again.empty()) << d.what;
  }
}

}  // namespace
}  // namespace vkphong::test
