// --shading auto's decision (shading/auto_shading.h) on procedural scenes: no
// device. The picks follow from the error model and the cost model of
// docs/bench.md; the checks say why each pick is the right one.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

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
  // pixel a visible triangle. By the cost model flat's per-vertex cost (28 ns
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
  // highlight moves with the view. Half the view's turn counts where a
  // highlight can be seen (the four point lights put one on some faces): not
  // 0, so flat (one colour a face) is not predicted exact.
  Scene s = sphere(80, 4, 40);
  for (glm::vec3& n : s.primitives[0].normals) n = glm::vec3(0, 0, 1);
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 256, 256);
  EXPECT_GT(f.highlight_share, 0.0);
  EXPECT_LT(f.highlight_share, 1.0);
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

TEST(AutoShading, AModelsFixedCostIsPaidOnceAndOnlyWhenItPays) {
  // Per draw: Phong 2 ms at error 0, fast-phong 1 ms at 0.001 of the frame's
  // mean FLIP. Fast-phong saves 1 ms a draw and costs the frame its fixed
  // model_fixed_ms (8.3 ms) once: one draw keeps Phong, twenty take fast-phong
  // (20 - 8.3 ms saved), and twenty within a budget that lets only five switch
  // keep Phong (5 < 8.3 ms).
  const double fixed = model_fixed_ms(ShadingModel::FastPhong);
  ASSERT_GT(fixed, 5.0);
  ASSERT_LT(fixed, 20.0);
  EXPECT_EQ(model_fixed_ms(ShadingModel::Phong), 0.0);
  const std::vector<AutoOption> draw = {{ShadingModel::Phong, 0, 2.0}, {ShadingModel::FastPhong, 0.001, 1.0}};
  AutoModels one = choose_auto_models({draw}, 0.01);
  ASSERT_EQ(one.draws.size(), 1u);
  EXPECT_EQ(one.draws[0].model, ShadingModel::Phong);
  EXPECT_DOUBLE_EQ(one.draws_ms + one.fixed_ms, 2.0);

  const std::vector<std::vector<AutoOption>> twenty(20, draw);
  AutoModels many = choose_auto_models(twenty, 0.05);
  for (const AutoOption& o : many.draws) EXPECT_EQ(o.model, ShadingModel::FastPhong);
  EXPECT_DOUBLE_EQ(many.fixed_ms, fixed);  // once, not per draw
  EXPECT_NEAR(many.draws_ms + many.fixed_ms, 20.0 + fixed, 1e-9);
  EXPECT_NEAR(many.flip, 0.02, 1e-12);

  AutoModels tight = choose_auto_models(twenty, 0.005);
  for (const AutoOption& o : tight.draws) EXPECT_EQ(o.model, ShadingModel::Phong);
  EXPECT_EQ(tight.flip, 0.0);

  // A model with no fixed cost is taken where it saves anything, beside Phong.
  std::vector<std::vector<AutoOption>> mixed = {draw, {{ShadingModel::Phong, 0, 2.0}, {ShadingModel::Gouraud, 0.004, 1.9}}};
  AutoModels m = choose_auto_models(mixed, 0.01);
  EXPECT_EQ(m.draws[0].model, ShadingModel::Phong);
  EXPECT_EQ(m.draws[1].model, ShadingModel::Gouraud);
  EXPECT_EQ(m.fixed_ms, 0.0);
}

// The decision on `s` at w x w and budget e, with what makes it: fast-phong's
// draw within the budget and cheaper than Phong's, flat's and Gouraud's over it.
AutoShading decide_where_only_fast_phong_fits(const Scene& s, int w, double e, double& saving) {
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], w, w);
  const double share = f.pixels / (double(w) * w), lights = double(s.lights.size());
  saving = predicted_draw_ms(f, ShadingModel::Phong, lights) - predicted_draw_ms(f, ShadingModel::FastPhong, lights);
  EXPECT_GT(saving, 0.0);
  EXPECT_LE(predicted_draw_flip(f, ShadingModel::FastPhong) * share, e);
  EXPECT_GT(predicted_draw_flip(f, ShadingModel::Gouraud) * share, e);
  EXPECT_GT(predicted_draw_flip(f, ShadingModel::Flat) * share, e);
  return decide(s, w, w, e);
}

TEST(AutoShading, FastPhongOnlyWhereItsDrawsSaveMoreThanItsFixedCost) {
  // 1,280 triangles at E = 0.005: only fast-phong's predicted error fits (0.0046
  // of the frame against Gouraud's 0.011). At 256x256 and 16 lights its draw
  // saves ~0.5 ms against Phong's, less than the geometry stage's fixed cost:
  // Phong. At 1024x1024 and 64 lights it saves ~50 ms: fast-phong.
  double saving = 0;
  const AutoShading small = decide_where_only_fast_phong_fits(sphere(1280, 16, 40), 256, 0.005, saving);
  EXPECT_LT(saving, model_fixed_ms(ShadingModel::FastPhong));
  ASSERT_EQ(small.draws.size(), 1u);
  EXPECT_EQ(small.draws[0].model, ShadingModel::Phong) << explain(small);
  EXPECT_DOUBLE_EQ(small.predicted_ms, small.phong_ms);
  EXPECT_EQ(small.fixed_ms, 0.0);

  const AutoShading large = decide_where_only_fast_phong_fits(sphere(1280, 64, 40), 1024, 0.005, saving);
  EXPECT_GT(saving, model_fixed_ms(ShadingModel::FastPhong));
  ASSERT_EQ(large.draws.size(), 1u);
  EXPECT_EQ(large.draws[0].model, ShadingModel::FastPhong) << explain(large);
  EXPECT_DOUBLE_EQ(large.fixed_ms, model_fixed_ms(ShadingModel::FastPhong));
  EXPECT_NEAR(large.predicted_ms, large.phong_ms - saving + large.fixed_ms, 1e-9);
  EXPECT_LE(large.predicted_flip, 0.005);
}

// A cube of half size 1 with a normal per face (24 vertices), seen from
// (0.6, 0.5, 3) so that its +Z, +X and +Y faces show, each face ~3,000 to
// 20,000 pixels at 256x256; a Phong highlight of n = 40; `towards_light`: one
// directional light from there.
Scene flat_faced_box(const glm::dvec3& towards_light) {
  Scene s;
  Primitive p;
  p.name = "box";
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = float(sign);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // counter-clockwise seen from outside
      const uint32_t base = uint32_t(p.positions.size());
      for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        p.positions.push_back(n + c.x * u + c.y * v);
        p.normals.push_back(n);
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + i);
    }
  s.primitives.push_back(p);
  Material m;
  m.diffuse = glm::dvec3(0.6, 0.3, 0.2);
  m.specular = glm::dvec3(0.5);
  m.shininess = 40;
  m.specular_model = SpecularModel::Phong;
  s.materials.push_back(m);
  Light l;
  l.type = LightType::Directional;
  l.direction = -glm::normalize(towards_light);
  l.intensity = glm::dvec3(1.0);
  s.lights.push_back(l);
  Camera c;
  c.camera_to_world = glm::inverse(glm::lookAt(glm::dvec3(0.6, 0.5, 3.0), glm::dvec3(0.0), glm::dvec3(0, 1, 0)));
  c.yfov = 0.9;
  s.cameras.push_back(c);
  return s;
}

TEST(AutoShading, AFlatFacedBoxWithNoHighlightOnItsVisibleFacesGetsFlat) {
  // The light from the right and in front: R = reflect(-L, N) is 60 degrees
  // or more from V on every visible face, the view's turn across a face
  // included (~0.3 rad), so cos^40 <= 1e-10: no highlight above 2^-12 can
  // show, the faces do not turn, a directional light is the same everywhere:
  // flat is exact (phi 0, predicted 0) and the cheapest at any budget.
  const Scene s = flat_faced_box({0.9, 0.0, 0.45});
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 256, 256);
  EXPECT_EQ(f.highlight_share, 0.0);
  EXPECT_EQ(f.normal_angle, 0.0);
  EXPECT_GT(f.pixels, 0.2 * 256 * 256);
  const AutoShading d = decide(s, 256, 256, 1e-4);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Flat) << explain(d);
  EXPECT_EQ(d.predicted_flip, 0.0);
}

TEST(AutoShading, FlatStaysCheapestWhenTheBoxHasTwoMaterials) {
  // The box above twice, with two materials: a render that bakes one material
  // at most bakes neither. Unbaked flat and Gouraud draws cost what baked ones
  // do since their vertex stage compiles once (shaders/opaque_uniforms.glsl;
  // docs/bench.md), so the decision has no per-draw term for it: flat, as above.
  Scene s = flat_faced_box({0.9, 0.0, 0.45});
  s.materials.push_back(s.materials[0]);
  s.primitives.push_back(s.primitives[0]);
  s.primitives[1].name = "box again";
  s.primitives[1].material = 1;
  const AutoShading d = decide_auto_shading(s, s.cameras[0], 256, 256, 1e-4);
  ASSERT_EQ(d.draws.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(d.draws[i].model, ShadingModel::Flat) << explain(d);
  EXPECT_LT(d.predicted_ms, d.phong_ms);
}

TEST(AutoShading, TheSameBoxWithAHighlightCentredOnAFaceKeepsPhong) {
  // The light mirrored about +Z's normal from the eye, seen from the face's
  // centre: R = V there, the highlight's peak (0.5) inside the face, which
  // flat's one value a face and Gouraud's corners miss. Phong at E = 0.001.
  const glm::dvec3 to_eye = glm::normalize(glm::dvec3(0.6, 0.5, 3.0) - glm::dvec3(0, 0, 1));
  const Scene s = flat_faced_box(glm::dvec3(-to_eye.x, -to_eye.y, to_eye.z));
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 256, 256);
  EXPECT_GT(f.highlight_share, 0.0);
  EXPECT_GT(predicted_draw_flip(f, ShadingModel::Flat), 0.001);
  const AutoShading d = decide(s, 256, 256, 0.001);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong) << explain(d);
  EXPECT_TRUE(d.draws[0].note.empty()) << "a trusted prediction, not a fallback";
}

TEST(AutoShading, AnExponentAboveTheFittedRangeFallsBackOnlyWhereAHighlightIsSeen) {
  // n = 2000 is outside the fit; with no highlight seen on any visible face
  // the draw is judged by its diffuse alone (flat, no fallback); with one
  // centred on a face it falls back to Phong and says why.
  Scene s = flat_faced_box({0.9, 0.0, 0.45});
  s.materials[0].shininess = 2000;
  AutoShading d = decide(s, 256, 256, 0.01);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Flat) << explain(d);
  EXPECT_TRUE(d.draws[0].note.empty()) << d.draws[0].note;
  const glm::dvec3 to_eye = glm::normalize(glm::dvec3(0.6, 0.5, 3.0) - glm::dvec3(0, 0, 1));
  s = flat_faced_box(glm::dvec3(-to_eye.x, -to_eye.y, to_eye.z));
  s.materials[0].shininess = 2000;
  d = decide(s, 256, 256, 0.01);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong) << explain(d);
  EXPECT_NE(d.draws[0].note.find("exponent"), std::string::npos) << d.draws[0].note;
}

TEST(AutoShading, APointLightNearALargeFaceMakesItsDiffuseVaryAcrossIt) {
  // No highlight (ks = 0): under the directional light flat is exact; a point
  // light 1.5 in front of +Z's face turns L by ~70 degrees across it and its
  // 1/d^2 by 1 - (1.5 / (1.5 + 1.41))^2 = 0.73: flat cannot follow it.
  Scene s = flat_faced_box({0.9, 0.0, 0.45});
  s.materials[0].specular = glm::dvec3(0.0);
  EXPECT_EQ(predicted_draw_flip(draw_features(s, s.primitives[0], s.cameras[0], 256, 256), ShadingModel::Flat), 0.0);
  s.lights[0].type = LightType::Point;
  s.lights[0].position = glm::dvec3(0.0, 0.0, 2.5);
  s.lights[0].intensity = glm::dvec3(2.0);
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 256, 256);
  EXPECT_EQ(f.highlight_share, 0.0);
  EXPECT_GT(f.normal_angle, 0.5);
  const AutoShading d = decide(s, 256, 256, 0.001);
  EXPECT_EQ(d.draws[0].model, ShadingModel::Phong) << explain(d);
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

TEST(AutoShading, FragmentInvocationsFollowWhatLavapipeRunsOnSubPixelTriangles) {
  // Measured once: `vkphong bench sphere:81920 --shading phong --size 320x240
  // --frames 1 --no-error --json out.json` ran fs_invocations = 264,320 on
  // ~22,600 covered pixels (llvmpipe shades whole quads: ~10 a visible
  // triangle of 0.9 px). The fit (area + 2 x perimeter - 1.25 a triangle) was
  // within 0.89-1.15x of every measured count (36 sphere and torus runs,
  // docs/bench.md); 1.25x either way is that spread with a margin. The covered
  // area, the error's weight, would be 12x low.
  const Scene s = sphere(81920, 4, 40);
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 320, 240);
  constexpr double kMeasured = 264320;
  EXPECT_GT(f.invocations, kMeasured / 1.25);
  EXPECT_LT(f.invocations, kMeasured * 1.25);
  EXPECT_LT(f.pixels, 0.1 * kMeasured);
  EXPECT_NEAR(f.pixels, 22632, 0.02 * 22632);  // pi r^2 of the projected disc, what the error weighs
}

TEST(AutoShading, FragmentInvocationsNeverFallBelowTheCoveredArea) {
  // Closed forms: a draw runs at least the fragments of the pixels it covers;
  // N triangles of perimeter p and area a each add 2 p - 1.25 above their area.
  EXPECT_DOUBLE_EQ(fragment_invocations(100, 0, 10), 100);      // no edges: slivers' negative term clamped
  EXPECT_DOUBLE_EQ(fragment_invocations(100, 1000, 10), 100 + 2000 - 12.5);
  EXPECT_DOUBLE_EQ(fragment_invocations(0, 0, 0), 0);
}

TEST(AutoShading, ADenseSphereAtASmallSizeGetsAVertexLitModel) {
  // sphere:81920 at 320x240, 4 lights, E = 0.01: with F = its covered pixels
  // the cost model put Phong's fragments at 2.17 ns x 22,600 x 4 = 0.2 ms
  // against ~1 ms of vertices, and kept Phong; lavapipe runs ~12x as many
  // fragments (above), and flat and Gouraud measured 1.2-1.4x faster
  // (docs/bench.md). Its error (phi ~0.03 rad) is far within the budget.
  const Scene s = sphere(81920, 4, 40);
  const AutoShading d = decide(s, 320, 240, 0.01);
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_TRUE(d.draws[0].model == ShadingModel::Flat || d.draws[0].model == ShadingModel::Gouraud) << explain(d);
  EXPECT_LE(d.predicted_flip, 0.01);
  // The error stays weighted by covered pixels, not by invocations.
  const DrawFeatures f = draw_features(s, s.primitives[0], s.cameras[0], 320, 240);
  EXPECT_NEAR(d.draws[0].predicted_flip, predicted_draw_flip(f, d.draws[0].model) * f.pixels / (320.0 * 240.0), 1e-12);
}

}  // namespace
}  // namespace vkphong
