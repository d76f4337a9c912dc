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
#include <regex>

#include <zlib.h>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "frame/frame_renderer.h"
#include "plane_scene.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "shading/pipeline_cache.h"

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

// The constants the host sets (Specialization::constants()) are the ones the
// shaders declare: the same ids with the same names (snake_case in C++,
// kCamelCase in GLSL), in shaders/specialization.glsl and the generated
// light_types.glsl. Ids are unique and leave no gap.
TEST(Specialization, HostConstantsAreTheShadersConstants) {
  std::map<uint32_t, std::string> glsl;
  for (const std::string& path : {std::string(VKPHONG_SOURCE_DIR) + "/shaders/specialization.glsl",
                                 std::string(VKPHONG_SHADER_OUT) + "/light_types.glsl"}) {
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    const std::regex decl(R"(layout\(constant_id = (\d+)\) const \w+ (k\w+))");
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, decl)) {
        EXPECT_TRUE(glsl.emplace(std::stoul(m[1]), m[2]).second) << line;
      }
    }
  }
  const auto constants = Specialization{}.constants();
  ASSERT_EQ(constants.size(), glsl.size());
  for (size_t i = 0; i < constants.size(); ++i) {
    EXPECT_EQ(constants[i].id, i);
    std::string camel = "k";
    bool upper = true;
    for (char c : constants[i].name) {
      if (c == '_') {
        upper = true;
      } else {
        camel += upper ? char(std::toupper(c)) : c;
        upper = false;
      }
    }
    EXPECT_EQ(glsl[constants[i].id], camel) << "constant_id " << constants[i].id;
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
