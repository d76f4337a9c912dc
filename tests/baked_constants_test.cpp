// Pipelines with a material's lighting values baked in as specialization
// constants (shaders/baked_constants.glsl: Phong's fragment stage, flat's and
// Gouraud's vertex and fragment stages) draw the image the uniform-buffer pipeline draws:
// the same arithmetic on the same fp32 numbers, which lavapipe folds and
// reassociates where they are constants.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "shaders/gpu_types.h"

namespace vkphong::test {
namespace {

// Baked against uniform loads, per channel value: lavapipe's NIR may
// reassociate a product of constants (a few fp32 ulps: up to 3 x 1.2e-7
// relative), and a highlight raises that to its shininess n (here up to 80):
// 3e-5 relative, with an absolute floor for values near 0. (Measured: Phong
// and flat 2e-7 relative, Gouraud's vertex stage up to 2e-5.)
constexpr double kBakedRel = 3e-5, kBakedAbs = 1e-6;

// every_term.gltf (each term, each light type and attenuation law) cut to its
// first `materials` materials' primitives, and to its first `lights` lights.
Scene every_term(size_t materials, size_t lights) {
  Scene s = load_gltf(std::string(VKPHONG_SOURCE_DIR) + "/scenes/every_term.gltf");
  s.primitives.erase(std::remove_if(s.primitives.begin(), s.primitives.end(),
                                    [&](const Primitive& p) { return p.material >= materials; }),
                     s.primitives.end());
  s.lights.resize(std::min(s.lights.size(), lights));
  return s;
}

class BakedConstantsTest : public DeviceTest {
 protected:
  // Renders `scene` with each model that bakes, baked (up to kMaxBakedMaterials) and not, and compares.
  void expect_same_image(const Scene& scene, const std::string& scene_name) {
    for (ShadingModel model : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat})
      expect_same_image(scene, model, scene_name + ", " + shading_model_info(model).name);
  }
  void expect_same_image(const Scene& scene, ShadingModel model, const std::string& what_string) {
    const char* what = what_string.c_str();
    RenderSettings settings;
    settings.width = 160;
    settings.height = 120;
    settings.shading = model;
    settings.max_baked_materials = SceneRequirements::kMaxBakedMaterials;
    const SceneRequirements r = analyse(scene, settings);
    ASSERT_TRUE(r.specialization().baked_constants) << what;
    const RenderResult baked = render(scene, settings);
    // (The renderer counts every pipeline it made in this test.)
    EXPECT_EQ(size_t(baked.pipelines_created - pipelines_before_), r.bakeable_materials)
        << what << ": one pipeline per material";
    settings.max_baked_materials = 0;
    ASSERT_FALSE(analyse(scene, settings).specialization().baked_constants);
    const RenderResult plain = render(scene, settings);
    pipelines_before_ = plain.pipelines_created;
    ASSERT_EQ(baked.image.pixels.size(), plain.image.pixels.size());
    double worst = 0.0;
    size_t lit = 0, worst_at = 0;
    for (size_t i = 0; i < plain.image.pixels.size(); ++i) {
      const double a = baked.image.pixels[i], b = plain.image.pixels[i];
      lit += b > 0.01;
      const double d = std::abs(a - b) / (kBakedRel * std::max(std::abs(a), std::abs(b)) + kBakedAbs);
      if (d > worst) {
        worst = d;
        worst_at = i;
      }
    }
    std::printf("%s: %zu values > 0.01, worst difference %.3g of the tolerance (value %zu: %.9g against %.9g)\n", what,
                lit, worst, worst_at, baked.image.pixels[worst_at], plain.image.pixels[worst_at]);
    EXPECT_GT(lit, plain.image.pixels.size() / 10) << what << ": the comparison must see lit pixels";
    EXPECT_LE(worst, 1.0) << what;
  }
  int pipelines_before_ = 0;
};

// Four materials and two lights: every value a constant.
TEST_F(BakedConstantsTest, EveryValueBakedDrawsTheUniformImage) {
  const Scene scene = every_term(4, 2);
  ASSERT_EQ(scene.lights.size(), 2u);
  expect_same_image(scene, "4 materials, 2 lights");
}

// Six lights, more than kBakedLights: the material and frame are constants,
// the lights uniform loads.
TEST_F(BakedConstantsTest, MoreLightsThanBakedReadTheRestFromTheBuffer) {
  const Scene scene = every_term(3, 6);
  ASSERT_GT(scene.lights.size(), size_t(gpu::kBakedLights));
  expect_same_image(scene, "3 materials, 6 lights");
}

// Past kMaxBakedMaterials a render keeps one pipeline for all materials; a
// render's own default bakes only where that adds no pipeline.
TEST(BakedConstants, OnlyFewMaterialsAreBaked) {
  RenderSettings settings;
  settings.shading = ShadingModel::Phong;
  settings.max_baked_materials = SceneRequirements::kMaxBakedMaterials;
  const Scene all = every_term(100, 100);
  ASSERT_GT(analyse(all, settings).bakeable_materials, SceneRequirements::kMaxBakedMaterials);
  EXPECT_FALSE(analyse(all, settings).specialization().baked_constants);
  EXPECT_EQ(analyse(all, settings).pipeline_variants().size(), 1u);
  const RenderSettings render_default{};
  EXPECT_FALSE(analyse(every_term(2, 2), render_default).specialization().baked_constants);
  EXPECT_TRUE(analyse(every_term(1, 2), render_default).specialization().baked_constants);
}

}  // namespace
}  // namespace vkphong::test
