// Closed forms for how a material's colour reaches the image
// (docs/scene-format.md): KHR_materials_unlit shows its base colour exactly,
// lights and ambient present; COLOR_0 multiplies the base colour wherever it
// goes, a metal's highlight too, under every shading model.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

class PbrTintUnlitTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("tint");
  }
  // A point light near the square and an ambient: anything lit would show.
  static PlaneSetup lit_plane(const json& material) {
    PlaneSetup s;
    s.material = material;
    s.ambient = {0.3, 0.25, 0.2};
    s.lights.push_back({{{"type", "point"}, {"color", {1.0, 0.9, 0.8}}, {"intensity", 3.0}},
                        {{"translation", {0.3, 0.4, 1.0}}}});
    return s;
  }
  RenderResult render_scene(const Scene& scene, const PlaneSetup& s, ShadingModel model) {
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.shading = model;
    return render(scene, settings);
  }
  std::string dir_;
};

// Unlit: every covered pixel is the base colour, exactly (fp32 products of
// numbers near 1: 1e-6), under every shading model; alpha 1 (coverage).
TEST_F(PbrTintUnlitTest, UnlitQuadIsItsBaseColourWithLightsPresent) {
  const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 1.0}}, {"metallicFactor", 0.0}}},
                         {"emissiveFactor", {1.0, 1.0, 1.0}},  // ignored by unlit
                         {"extensions", {{"KHR_materials_unlit", json::object()}}}};
  PlaneSetup s = lit_plane(material);
  const std::string path = write_plane_scene(s, dir_ + "/unlit.gltf");
  // extensionsRequired as UnlitTest has it: loaded, not refused.
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  json doc = json::parse(text.str());
  doc["extensionsUsed"] = {"KHR_materials_unlit", "KHR_lights_punctual"};
  doc["extensionsRequired"] = {"KHR_materials_unlit"};
  write_json(doc, path);
  const Scene scene = load_gltf(path);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_TRUE(scene.materials[0].unlit);
  for (ShadingModel model : kAllShadingModels) {
    const Image img = render_scene(scene, s, model).image;
    int covered = 0;
    double worst = 0.0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (img.at(x, y, 3) < 1.0) continue;
        ++covered;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(img.at(x, y, c) - 0.25 * (c + 1)));
      }
    EXPECT_GT(covered, s.width * s.height / 4) << to_string(model);
    EXPECT_LT(worst, 1e-6) << to_string(model);
  }
}

// COLOR_0 = k on every vertex of a metal (white base) renders as the same
// metal with base colour k and no COLOR_0: the mapping is linear in the base
// colour, so the two are the same numbers up to fp32 rounding (fast-phong's
// split of its terms: 3e-5; 1e-4 relative as the other lighting tests). Fully metallic and half metallic (its dielectric F0 0.02 is not
// tinted), under every shading model.
TEST_F(PbrTintUnlitTest, VertexColourOnAMetalIsTheBaseColour) {
  const glm::vec4 k(0.9f, 0.3f, 0.1f, 1.0f);
  for (double metallic : {1.0, 0.5}) {
    auto material = [&](const glm::vec4& base) {
      return json{{"pbrMetallicRoughness", {{"baseColorFactor", {base.r, base.g, base.b, 1.0}},
                                            {"metallicFactor", metallic}, {"roughnessFactor", 0.45}}}};
    };
    PlaneSetup white = lit_plane(material(glm::vec4(1.0f)));
    PlaneSetup tinted = lit_plane(material(k));
    Scene coloured = load_gltf(write_plane_scene(white, dir_ + "/white.gltf"));
    for (Primitive& p : coloured.primitives) p.colors.assign(p.positions.size(), k);
    const Scene plain = load_gltf(write_plane_scene(tinted, dir_ + "/tinted.gltf"));
    for (ShadingModel model : kAllShadingModels) {
      const Image a = render_scene(coloured, white, model).image, b = render_scene(plain, tinted, model).image;
      double worst = 0.0, peak = 0.0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
          for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)) / std::max(double(b.at(x, y, c)), 1e-3));
            peak = std::max(peak, double(b.at(x, y, c)));
          }
      EXPECT_LT(worst, 1e-4) << to_string(model) << " metallic " << metallic;
      EXPECT_GT(peak, 0.5) << "lit";
    }
  }
}

}  // namespace
}  // namespace vkphong::test
