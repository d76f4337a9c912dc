// --shading auto's decision (shading/auto_shading.h) on procedural scenes: no
// device. The picks follow from the error model and the cost model of
// docs/bench.md; the checks say why each pick is the right one.
#include <gtest/gtest.h>

#include "bench/procedural.h"
#include "scene/camera.h"
#include "shading/auto_shading.h"

namespace vkphong {
namespace {

Scene sphere(size_t triangles, int lights, double shininess) {
  bench::ProceduralSpec spec;
  spec.triangles = triangles;
  spec.lights = lights;
  Scene s = bench::make_procedural_scene(spec);
  s.materials[0].shininess = shininess;
  return s;
}

AutoShading decide(const Scene& s, int w, int h, double budget) {
  return decide_auto_shading(s, s.cameras.at(0), w, h, budget);
}

TEST(AutoShading, SubPixelTrianglesGetFlat) {
  // ~24,000 triangles on ~6,400 covered pixels of a 128x128 frame: half a
  // pixel a visible triangle. By the cost model flat's per-vertex cost (40 ns
  // a vertex) then exceeds Phong's (22 ns) by less than 32 lights cost Phong's
  // per-fragment loop (2.17 ns a fragment and light, flat's 0.12).
  const Scene s = sphere(24000, 32, 40);
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 128, 128);
  EXPECT_LT(f.triangle_px, 1.0);
  EXPECT_TRUE(f.untrusted.empty()) << f.untrusted;
  const AutoShading d = decide(s, 128, 128, 0.01);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Flat) << explain(d);
  EXPECT_LE(d.predicted_flip, 0.01);
  EXPECT_LT(d.predicted_ms, d.phong_ms);
}

TEST(AutoShading, VertexColoursKeepFlatOutEvenOnSubPixelTriangles) {
  // The scene above with a colour per vertex: flat would take one a triangle,
  // an error the model does not predict, so flat is not offered.
  Scene s = sphere(24000, 32, 40);
  std::vector<glm::vec4>& colours = s.primitives[0].colors;
  for (size_t v = 0; v < s.primitives[0].positions.size(); ++v) colours.push_back({v % 2 ? 1.0f : 0.2f, 0.5f, 0.5f, 1.0f});
  EXPECT_TRUE(draw_features(s, s.primitives[0], s.cameras[0], 128, 128).colour_varies);
  const AutoShading d = decide(s, 128, 128, 0.01);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_NE(d.draws[0].model, ShadingModel::Flat) << explain(d);
  EXPECT_LE(d.predicted_flip, 0.01);
}

TEST(AutoShading, TheViewTurningAcrossATriangleCountsWhereTheNormalDoesNot) {
  // The coarse sphere with one normal everywhere: no normal turns, but each
  // large triangle is seen under a different angle at its corners, and the
  // highlight moves with the view. Half the view's turn counts: not 0, so
  // flat (one colour a face) is not predicted exact.
  Scene s = sphere(80, 4, 40);
  for (glm::vec3& n : s.primitives[0].normals) n = glm::vec3(0, 0, 1);
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 256, 256);
  EXPECT_GT(f.normal_angle, 0.02);
  EXPECT_GT(predicted_draw_flip(f, ShadingModel::Flat), 0.0);
  const AutoShading d = decide(s, 256, 256, 1e-4);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong) << explain(d);
}

TEST(AutoShading, CoarseSphereWithASharpHighlightGetsPhongAtASmallBudget) {
  const Scene s = sphere(200, 4, 150);
  const AutoShading d = decide(s, 256, 256, 0.001);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong) << explain(d);
  EXPECT_TRUE(d.draws[0].note.empty()) << "a trusted prediction, not a fallback";
  // The same sphere at a loose budget may go cheaper, never over the budget.
  const AutoShading loose = decide(s, 256, 256, 0.5);
  EXPECT_LE(loose.predicted_flip, 0.5);
  EXPECT_LE(loose.predicted_ms, loose.phong_ms);
}

TEST(AutoShading, PredictedErrorFallsWithTheNormalsTurnPerTriangle) {
  const Scene coarse = sphere(500, 4, 40), fine = sphere(50000, 4, 40);
  const DrawFeatures fc = draw_features(coarse, coarse.primitives[0], coarse.cameras[0], 256, 256);
  const DrawFeatures ff = draw_features(fine, fine.primitives[0], fine.cameras[0], 256, 256);
  EXPECT_GT(fc.normal_angle, 5 * ff.normal_angle);
  for (ShadingModel m : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::FastPhong})
    EXPECT_GT(predicted_draw_flip(fc, m), predicted_draw_flip(ff, m)) << to_string(m);
  EXPECT_EQ(predicted_draw_flip(fc, ShadingModel::Phong), 0.0);
  // The visible side's area, the same at any tessellation (both sides would double it).
  EXPECT_GT(ff.pixels, 0.2 * 256 * 256);
  EXPECT_LT(ff.pixels, 0.6 * 256 * 256);
  EXPECT_NEAR(fc.pixels, ff.pixels, 0.05 * ff.pixels);
}

TEST(AutoShading, NoTrustedPredictionFallsBackToPhongAndSaysWhy) {
  Scene s = sphere(200, 4, 40);
  s.materials[0].maps[int(MapSlot::Normal)].texture = 0;  // a normal map: not fitted
  AutoShading d = decide(s, 128, 128, 0.5);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong);
  EXPECT_NE(d.draws[0].note.find("normal map"), std::string::npos) << d.draws[0].note;
  s = sphere(200, 4, 2000);  // far outside the fitted exponents
  d = decide(s, 128, 128, 0.5);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong);
  EXPECT_NE(d.draws[0].note.find("exponent"), std::string::npos) << d.draws[0].note;
}

TEST(AutoShading, ApplyGivesEachDrawItsModelSplittingSharedMaterials) {
  Scene s = sphere(200, 4, 40);
  s.primitives.push_back(s.primitives[0]);
  s.primitives[1].name = "copy";
  AutoShading d;
  d.draws = {{"a", ShadingModel::Flat}, {"b", ShadingModel::Phong}};
  apply_auto_shading(s, d);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[s.primitives[0].material].shading, ShadingModel::Flat);
  EXPECT_EQ(s.materials[s.primitives[1].material].shading, ShadingModel::Phong);
}

}  // namespace
}  // namespace vkphong
