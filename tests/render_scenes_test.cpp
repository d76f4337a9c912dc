// The shipped scenes and (where present) the third-party assets render on
// lavapipe: finite, non-negative, non-trivial images, no validation message,
// and only the pipelines the scene needs.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "assets.h"
#include "device_fixture.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

std::string scene_path(const std::string& name) { return std::string(VKPHONG_SOURCE_DIR) + "/scenes/" + name; }

struct ImageStats {
  size_t non_finite = 0, negative = 0, covered = 0;
  double max = 0.0, mean = 0.0;
};

ImageStats stats(const Image& img) {
  ImageStats s;
  double sum = 0.0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        float v = img.at(x, y, c);
        if (!std::isfinite(v)) ++s.non_finite;
        if (v < 0.0f) ++s.negative;
        if (c < 3 && std::isfinite(v)) {
          s.max = std::max(s.max, double(v));
          sum += v;
        }
      }
      s.covered += img.at(x, y, 3) > 0.0f;
    }
  s.mean = sum / (3.0 * img.width * img.height);
  return s;
}

class SceneRenderTest : public DeviceTest {};

TEST_F(SceneRenderTest, DefaultSceneIsFiniteAndNonTrivialWithOnePipeline) {
  Scene scene = load_gltf(scene_path("default.gltf"));
  ASSERT_EQ(scene.primitives.size(), 15u);
  ASSERT_EQ(scene.lights.size(), 1u);
  RenderSettings s;
  s.width = 256;
  s.height = 192;
  RenderResult r = render(scene, s);
  ImageStats st = stats(r.image);
  EXPECT_EQ(st.non_finite, 0u);
  EXPECT_EQ(st.negative, 0u);
  // 15 spheres cover roughly a third of the frame; highlights reach above the diffuse level.
  EXPECT_GT(st.covered, size_t(0.2 * 256 * 192));
  EXPECT_LT(st.covered, size_t(0.6 * 256 * 192));
  EXPECT_GT(st.max, 0.6);
  EXPECT_GT(st.mean, 0.05);
  EXPECT_EQ(r.pipelines_created, 1) << "the default scene uses Phong shading only";
}

TEST_F(SceneRenderTest, ShadingCompareBuildsExactlyTheThreePipelinesItUses) {
  Scene scene = load_gltf(scene_path("shading_compare.gltf"));
  RenderSettings s;
  s.width = 192;
  s.height = 96;
  RenderResult r = render(scene, s);
  EXPECT_EQ(r.pipelines_created, 3);
  EXPECT_EQ(stats(r.image).non_finite, 0u);
  // --shading overrides every material: one pipeline.
  FrameRenderer fresh(*ctx_);
  s.shading = ShadingModel::Gouraud;
  EXPECT_EQ(fresh.render(scene, s).pipelines_created, 1);
}

TEST_F(SceneRenderTest, RendersAreBitIdenticalWhenRepeated) {
  Scene scene = load_gltf(scene_path("shading_compare.gltf"));
  RenderSettings s;
  s.width = 160;
  s.height = 80;
  RenderResult a = render(scene, s), b = render(scene, s);
  ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
  EXPECT_EQ(0, std::memcmp(a.image.pixels.data(), b.image.pixels.data(), a.image.pixels.size() * sizeof(float)));
}

// Every glTF/GLB of the shared assets and of assets-next (files that needed newer
// support: Draco, specular-glossiness with every map), malformed/ left out.
std::vector<std::string> asset_files() {
  std::vector<std::string> files;
  for (const auto& dir : {assets_dir(), assets_next_dir()}) {
    if (!dir) continue;
    std::error_code ec;
    for (auto& e : std::filesystem::recursive_directory_iterator(*dir, ec)) {
      const std::string p = e.path().string();
      if (p.find("/malformed/") != std::string::npos) continue;
      const auto ext = e.path().extension();
      if (ext == ".gltf" || ext == ".glb") files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The shading models the every-asset test renders with: all six, or the ones
// $VKPHONG_TEST_MODELS lists (comma-separated). tools/sanitize.sh lists one: ASan
// instruments only vkphong's host code, which is the same for every model but the
// pipelines it builds, and 174 renders under ASan were its slowest test (164 s).
std::vector<ShadingModel> models_to_test() {
  const char* env = std::getenv("VKPHONG_TEST_MODELS");
  if (!env || !*env) return {std::begin(kAllShadingModels), std::end(kAllShadingModels)};
  std::vector<ShadingModel> models;
  std::stringstream list(env);
  for (std::string name; std::getline(list, name, ',');) {
    auto m = parse_shading_model(name);
    if (!m) throw std::runtime_error("VKPHONG_TEST_MODELS: unknown shading model " + name);
    models.push_back(*m);
  }
  return models;
}

TEST_F(SceneRenderTest, EveryAssetRendersUnderEveryShadingModel) {
  std::vector<std::string> files = asset_files();
  if (files.empty()) GTEST_SKIP() << "no test assets: set VKPHONG_ASSETS or provide ../shared/assets";
  if (!assets_next_dir()) std::cout << "[ note ] no ../shared/assets-next (VKPHONG_ASSETS_NEXT): its files are not rendered\n";
  for (const std::string& f : files) {
    Scene scene = load_gltf(f);
    // The shipped files use only what vkphong draws: no map is ignored, nothing is dropped
    // or replaced (animated files are posed: no warning either).
    for (const std::string& w : scene.warnings) ADD_FAILURE() << f << ": " << w;
    for (ShadingModel m : models_to_test()) {
      RenderSettings s;
      s.width = 64;
      s.height = 48;
      s.shading = m;
      RenderResult r = render(scene, s);
      ImageStats st = stats(r.image);
      EXPECT_EQ(st.non_finite, 0u) << f << " " << to_string(m);
      EXPECT_EQ(st.negative, 0u) << f << " " << to_string(m);
      EXPECT_GT(st.covered, 0u) << f << " " << to_string(m) << ": nothing drawn";
    }
  }
}

}  // namespace
}  // namespace vkphong::test
