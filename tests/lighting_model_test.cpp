// The whole lighting model on the GPU against the CPU reference: every term,
// every light type, 256 lights, distributed lights, double-sided faces, the
// AOV layers (which must sum to the beauty image) and the three precisions.
// Tolerances: fp32 1e-4 relative as in render_closed_form_test.cpp; the
// fp16 and fp64 figures are measured and printed (docs/lighting.md).
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

json node_at(double x, double y, double z) { return {{"translation", {x, y, z}}}; }

// A spot on +Z aimed at the origin: glTF lights point along local -Z, which is
// already the way to the square.
json spot(double inner, double outer, const json& extras = nullptr) {
  json l = {{"type", "spot"}, {"color", {1.0, 0.9, 0.7}}, {"intensity", 3.0},
            {"spot", {{"innerConeAngle", inner}, {"outerConeAngle", outer}}}};
  if (!extras.is_null()) l["extras"] = extras;
  return l;
}

// Every term and light type at once: emission, ambient, Schlick-weighted
// Phong highlight, transmission (eta 1.3), a point light with 1/d^2 and a
// range, a smooth spot, a Warn spot with custom attenuation, a directional light.
PlaneSetup everything_scene() {
  PlaneSetup s;
  s.material = common_material("PHONG", {0.1f, 0.2f, 0.3f}, {0.5f, 0.4f, 0.3f}, {0.6f, 0.5f, 0.4f}, 30.0,
                               {{"kt", 0.4}, {"nt", 5.0}, {"eta", {1.0, 1.02}}, {"specularWeight", "schlick"}});
  s.material["extensions"]["KHR_materials_common"]["values"]["emission"] = {0.02, 0.01, 0.03, 1.0};
  s.ambient = {0.2, 0.25, 0.3};
  s.lights.push_back({{{"type", "point"}, {"color", {1.0, 0.8, 0.6}}, {"intensity", 2.0}, {"range", 4.0}},
                      node_at(0.4, 0.6, 1.2)});
  s.lights.push_back({spot(0.2, 0.5), node_at(-0.3, 0.2, 1.5)});
  s.lights.push_back({spot(0.0, 0.6, {{"spotExponent", 8.0}, {"attenuation", {0.5, 0.2, 0.1}}}), node_at(0.5, -0.5, 2.0)});
  // A directional light shining down -Z and tilted: rotation of 0.3 rad about X.
  s.lights.push_back({{{"type", "directional"}, {"intensity", 0.5}},
                      {{"rotation", {std::sin(0.15), 0.0, 0.0, std::cos(0.15)}}}});
  // Light from far behind the square, seen through it by the transmitted term
  // where N.L < -eta N.V (with eta2/eta1 = 1.02, towards the square's edges).
  s.lights.push_back({{{"type", "point"}, {"intensity", 20.0}}, node_at(0.0, 0.0, -5.0)});
  return s;
}

class LightingModelTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("lighting");
  }
  RenderResult render_plane(const PlaneSetup& s, ShadingModel model, Precision precision, bool aov, Scene* loaded = nullptr) {
    Scene scene = load_gltf(write_plane_scene(s, dir_ + "/plane.gltf"));
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.shading = model;
    settings.precision = precision;
    settings.aov = aov;
    // Exact: past the baked light count no light or highlight within an error
    // share is left out (light_tiles_render_test.cpp tests that bound), so every
    // layer holds fp32's relative tolerance, also where it is small.
    settings.light_cull_error = 0.0;
    RenderResult r = render(scene, settings);
    if (loaded) *loaded = std::move(scene);
    return r;
  }
  // Relative errors of a layer (R, G, B of `layer`, or the beauty image for "")
  // against `want`, over the given pixels; the floor 1e-3 keeps near-black
  // values from dominating with meaningless ratios.
  static std::vector<double> rel_errors(const Image& img, const std::vector<PixelReference>& refs,
                                        const std::string& layer, glm::dvec3 (*want)(const PixelReference&)) {
    const std::string prefix = layer.empty() ? "" : layer + ".";
    const int c0 = img.channel_index(prefix + "R");
    std::vector<double> errors;
    for (const PixelReference& r : refs) {
      glm::dvec3 w = want(r);
      for (int c = 0; c < 3; ++c)
        errors.push_back(std::abs(img.at(r.x, r.y, c0 + c) - w[c]) / std::max(std::abs(w[c]), 1e-3));
    }
    return errors;
  }
  static double max_rel_error(const Image& img, const std::vector<PixelReference>& refs, const std::string& layer,
                              glm::dvec3 (*want)(const PixelReference&)) {
    std::vector<double> e = rel_errors(img, refs, layer, want);
    return e.empty() ? 0.0 : *std::max_element(e.begin(), e.end());
  }
  std::string dir_;
};

TEST_F(LightingModelTest, EveryTermMatchesTheReferenceInItsOwnLayer) {
  PlaneSetup s = everything_scene();
  Scene scene;
  RenderResult r = render_plane(s, ShadingModel::Phong, Precision::Fp32, true, &scene);
  ASSERT_EQ(scene.lights.size(), 5u);
  std::vector<PixelReference> refs = phong_reference(scene, s);
  ASSERT_GT(refs.size(), size_t(s.width * s.height / 4));
  using P = const PixelReference&;
  struct Layer { const char* name; glm::dvec3 (*want)(P); };
  const Layer layers[] = {
      {"", [](P r) { return r.terms.total(); }},
      {"emission", [](P r) { return r.terms.emission; }},
      {"ambient", [](P r) { return r.terms.ambient; }},
      {"diffuse", [](P r) { return r.terms.diffuse; }},
      {"specular", [](P r) { return r.terms.specular; }},
      {"transmitted", [](P r) { return r.terms.transmitted; }},
  };
  for (const Layer& l : layers) {
    double err = max_rel_error(r.image, refs, l.name, l.want);
    std::printf("layer %-12s max relative error %.3g\n", *l.name ? l.name : "beauty", err);
    EXPECT_LT(err, 1e-4) << (*l.name ? l.name : "beauty");
  }
  // The transmitted term is really exercised, and so is every light type.
  double transmitted = 0.0;
  for (const PixelReference& ref : refs) transmitted = std::max(transmitted, ref.terms.transmitted.x);
  EXPECT_GT(transmitted, 0.005);
  // Normal and depth layers: the interpolated normal, and the camera distance (the square is at z = 0).
  const int nx = r.image.channel_index("normal.X"), dz = r.image.channel_index("depth.Z");
  ASSERT_GE(nx, 0);
  ASSERT_GE(dz, 0);
  for (const PixelReference& ref : refs) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.image.at(ref.x, ref.y, nx + c), ref.normal[c], 1e-5);
    ASSERT_NEAR(r.image.at(ref.x, ref.y, dz), ref.depth, 1e-5);
  }
}

// Driven by the light-type table (scene/light_types.h): each type of
// kLightTypes alone, specialised (its count constant and its loop, from the
// generated light_types.glsl) and --uber (the tag switch), against the reference.
// A new type fails here until everything_scene() has one and the shaders light
// it as the reference does.
TEST_F(LightingModelTest, EachLightTypeAloneMatchesTheReference) {
  PlaneSetup s = everything_scene();
  Scene scene = load_gltf(write_plane_scene(s, dir_ + "/types.gltf"));
  const std::vector<Light> all = scene.lights;
  for (const LightTypeInfo& type : kLightTypes) {
    scene.lights.clear();
    for (const Light& l : all)
      if (l.type == type.type) scene.lights.push_back(l);
    ASSERT_FALSE(scene.lights.empty()) << "everything_scene() has no " << type.name << " light";
    const std::vector<PixelReference> refs = phong_reference(scene, s);
    for (bool uber : {false, true}) {
      RenderSettings settings;
      settings.width = s.width;
      settings.height = s.height;
      settings.shading = ShadingModel::Phong;
      settings.uber = uber;
      const double err = max_rel_error(render(scene, settings).image, refs, "",
                                       [](const PixelReference& r) { return r.terms.total(); });
      EXPECT_LT(err, 1e-4) << type.name << (uber ? " uber" : " specialised");
    }
  }
}

TEST_F(LightingModelTest, LayersSumToTheBeautyImageUnderEveryModelAndPrecision) {
  PlaneSetup s = everything_scene();
  for (ShadingModel model : kAllShadingModels)
    for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
      RenderResult r = render_plane(s, model, p, true);
      const Image& img = r.image;
      const char* layers[] = {"emission", "ambient", "diffuse", "specular", "transmitted"};
      double worst = 0.0;
      size_t covered = 0;
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
          if (img.at(x, y, 3) == 0.0f) continue;
          ++covered;
          for (int c = 0; c < 3; ++c) {
            double sum = 0.0;
            for (const char* l : layers) sum += img.at(x, y, img.channel_index(std::string(l) + "." + "RGB"[c]));
            const double beauty = img.at(x, y, c);
            worst = std::max(worst, std::abs(sum - beauty) / std::max(beauty, 1e-6));
          }
        }
      EXPECT_GT(covered, 0u);
      // fp32 sums of five terms: a few ulp. The beauty of Gouraud and flat is the
      // interpolated total, the layers are interpolated separately: still ulps.
      EXPECT_LT(worst, 1e-5) << to_string(model) << " " << to_string(p);
    }
}

TEST_F(LightingModelTest, PrecisionErrorsOnTheSameSamplePoints) {
  // The same plane, the same pixels, per precision: max relative error of the
  // beauty image against the double-precision reference (Phong shading).
  PlaneSetup s = everything_scene();
  double err[3] = {}, p99[3] = {};
  for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    Scene scene;
    RenderResult r = render_plane(s, ShadingModel::Phong, p, false, &scene);
    std::vector<double> e = rel_errors(r.image, phong_reference(scene, s), "",
                                       [](const PixelReference& ref) { return ref.terms.total(); });
    std::sort(e.begin(), e.end());
    err[int(p)] = e.back();
    p99[int(p)] = e[e.size() * 99 / 100];
    std::printf("precision %s: relative error max %.3g, 99th percentile %.3g, median %.3g over %zu samples\n",
                to_string(p), e.back(), p99[int(p)], e[e.size() / 2], e.size());
  }
  EXPECT_LT(err[int(Precision::Fp32)], 1e-4);
  // fp64 arithmetic on fp32 inputs (positions, normals, parameters): no worse than fp32.
  EXPECT_LE(err[int(Precision::Fp64)], err[int(Precision::Fp32)] * 1.5);
  // fp16 has an 11-bit significand (4.9e-4 relative per operation); the
  // highlight's power n = 30 and the spot cones' narrow cosine ranges amplify it.
  // Bounds from the measured figures (docs/lighting.md) with 2x margin.
  EXPECT_LT(p99[int(Precision::Fp16)], 0.1);
  EXPECT_LT(err[int(Precision::Fp16)], 0.8);
  EXPECT_GT(err[int(Precision::Fp16)], err[int(Precision::Fp32)]) << "fp16 must really run in 16 bits";
}

TEST_F(LightingModelTest, TwoHundredFiftySixMixedLights) {
  PlaneSetup s;
  s.material = common_material("BLINN", {0.1f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, {0.3f, 0.3f, 0.3f}, 40.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 256; ++i) {
    json node = node_at(1.5 * u(rng), 1.5 * u(rng), 0.5 + 1.5 * (u(rng) + 1.0));
    switch (i % 4) {
      case 0: s.lights.push_back({{{"type", "point"}, {"intensity", 0.02}}, node}); break;
      case 1: s.lights.push_back({spot(0.1, 0.7), node}); break;
      case 2: s.lights.push_back({spot(0.0, 0.9, {{"spotExponent", 4.0}}), node}); break;
      default: s.lights.push_back({{{"type", "directional"}, {"intensity", 0.005}}, {}}); break;
    }
  }
  for (auto& l : s.lights)
    if (l.first["type"] == "spot") l.first["intensity"] = 0.03;
  Scene scene;
  RenderResult r = render_plane(s, ShadingModel::Phong, Precision::Fp32, false, &scene);
  ASSERT_EQ(scene.lights.size(), 256u);
  double err = max_rel_error(r.image, phong_reference(scene, s), "",
                             [](const PixelReference& ref) { return ref.terms.total(); });
  std::printf("256 lights: max relative error %.3g\n", err);
  EXPECT_LT(err, 1e-4);
}

TEST_F(LightingModelTest, DistributedLightsAreTheSumOfTheirSamples) {
  // A 3 x 2 rectangle light equals six point lights of a sixth of its
  // intensity at its cell centres; a tube of 4 samples, four along local X.
  PlaneSetup shaped;
  shaped.material = common_material("PHONG", {0, 0, 0}, {0.6f, 0.6f, 0.6f}, {0.4f, 0.4f, 0.4f}, 20.0);
  json rect = {{"type", "point"}, {"intensity", 3.0}};
  rect["extras"]["shape"] = {{"type", "rect"}, {"size", {0.6, 0.4}}, {"samples", {3, 2}}};
  json tube = {{"type", "point"}, {"intensity", 2.0}};
  tube["extras"]["shape"] = {{"type", "tube"}, {"length", 0.8}, {"samples", 4}};
  shaped.lights.push_back({rect, node_at(0.1, 0.2, 1.0)});
  shaped.lights.push_back({tube, node_at(-0.3, -0.2, 0.8)});
  PlaneSetup explicit_samples = shaped;
  explicit_samples.lights.clear();
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
      explicit_samples.lights.push_back({{{"type", "point"}, {"intensity", 0.5}},
                                         node_at(0.1 + (i - 1) * 0.2, 0.2 + (j - 0.5) * 0.2, 1.0)});
  for (int i = 0; i < 4; ++i)
    explicit_samples.lights.push_back({{{"type", "point"}, {"intensity", 0.5}}, node_at(-0.3 + (i - 1.5) * 0.2, -0.2, 0.8)});
  Scene scene;
  RenderResult a = render_plane(shaped, ShadingModel::Phong, Precision::Fp32, false, &scene);
  ASSERT_EQ(scene.lights.size(), 10u);
  RenderResult b = render_plane(explicit_samples, ShadingModel::Phong, Precision::Fp32, false);
  double worst = 0.0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i)
    worst = std::max(worst, double(std::abs(a.image.pixels[i] - b.image.pixels[i])) / std::max(1e-3f, b.image.pixels[i]));
  EXPECT_LT(worst, 1e-5);
}

TEST_F(LightingModelTest, DoubleSidedBackFacesAreLitWithTheFlippedNormal) {
  PlaneSetup s;
  s.reversed_winding = true;  // the camera sees the back face
  s.material = common_material("PHONG", {0, 0, 0}, {0.7f, 0.5f, 0.3f}, {0.5f, 0.5f, 0.5f}, 20.0);
  s.lights.push_back({{{"type", "point"}, {"intensity", 2.0}}, node_at(0.3, 0.4, 1.2)});
  // Single-sided: culled, nothing drawn.
  RenderResult culled = render_plane(s, ShadingModel::Phong, Precision::Fp32, false);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) ASSERT_EQ(culled.image.at(x, y, 3), 0.0f);
  s.material["doubleSided"] = true;
  Scene scene;
  RenderResult phong = render_plane(s, ShadingModel::Phong, Precision::Fp32, false, &scene);
  double err = max_rel_error(phong.image, phong_reference(scene, s), "",
                             [](const PixelReference& ref) { return ref.terms.total(); });
  EXPECT_LT(err, 1e-4);
  // The other models approximate Phong: lit as it is, not black. With the
  // unflipped normal the light is behind the surface and, the ambient being
  // 0, only the specular leak of no model is left: the sum of R, G and B
  // (alpha left out: it is 1 wherever anything is drawn) would be 0.
  auto rgb_sum = [](const Image& im) {
    double sum = 0.0;
    for (size_t i = 0; i < im.pixels.size(); ++i)
      if (i % 4 != 3) sum += im.pixels[i];
    return sum;
  };
  const double want = rgb_sum(phong.image);
  ASSERT_GT(want, 0.0);
  for (ShadingModel model : {ShadingModel::Gouraud, ShadingModel::Flat, ShadingModel::Hybrid, ShadingModel::FastPhong}) {
    const double ratio = rgb_sum(render_plane(s, model, Precision::Fp32, false).image) / want;
    std::printf("%s: sum of R, G, B / Phong's %.3f\n", to_string(model), ratio);
    EXPECT_GT(ratio, 0.5) << to_string(model);
    EXPECT_LT(ratio, 2.0) << to_string(model);
  }
}

// A file with no lights and no ambient gets the default rig (resolve_lighting):
// plain directional lights and an ambient that the reference evaluates the
// same way, so Phong fp32 is within the usual 1e-4 of it, term by term; the
// other shading models and precisions draw the same rig (the mean of R over
// the square within 5% of the reference's: they approximate the lighting, a
// missing or different light would move it by far more).
TEST_F(LightingModelTest, DefaultRigIsPlainLightsTheReferenceSees) {
  PlaneSetup s;
  s.material = {{"pbrMetallicRoughness",
                 {{"baseColorFactor", {0.8, 0.5, 0.3, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}};
  Scene scene = load_gltf(write_plane_scene(s, dir_ + "/unlit.gltf"));
  RenderSettings settings;
  settings.width = s.width;
  settings.height = s.height;
  settings.shading = ShadingModel::Phong;
  settings.aov = true;
  ASSERT_TRUE(resolve_lighting(scene, settings, nullptr));
  ASSERT_EQ(scene.lights.size(), 2u);
  const std::vector<PixelReference> refs = phong_reference(scene, s);
  const RenderResult r = render(scene, settings);
  using P = const PixelReference&;
  EXPECT_LT(max_rel_error(r.image, refs, "", [](P p) { return p.terms.total(); }), 1e-4);
  EXPECT_LT(max_rel_error(r.image, refs, "ambient", [](P p) { return p.terms.ambient; }), 1e-4);
  EXPECT_LT(max_rel_error(r.image, refs, "diffuse", [](P p) { return p.terms.diffuse; }), 1e-4);
  EXPECT_LT(max_rel_error(r.image, refs, "specular", [](P p) { return p.terms.specular; }), 1e-4);
  double want = 0.0;
  for (P p : refs) want += p.terms.total().x;
  want /= double(refs.size());
  EXPECT_GT(want, 0.3) << "the rig should light the square, not leave it dark";
  // Each model once (a pipeline each: lavapipe compiles ~1 s apiece), the
  // precisions under Phong.
  std::vector<std::pair<ShadingModel, Precision>> runs;
  for (ShadingModel model : kAllShadingModels)
    if (model != ShadingModel::Phong) runs.push_back({model, Precision::Fp32});
  if (ctx_->has_float16()) runs.push_back({ShadingModel::Phong, Precision::Fp16});
  if (ctx_->has_float64()) runs.push_back({ShadingModel::Phong, Precision::Fp64});
  for (const auto& [model, precision] : runs) {
    RenderSettings m = settings;
    m.shading = model;
    m.precision = precision;
    m.aov = false;
    const Image img = render(scene, m).image;
    double mean = 0.0;
    for (P p : refs) mean += img.at(p.x, p.y, 0);
    mean /= double(refs.size());
    EXPECT_NEAR(mean, want, 0.05 * want) << to_string(model) << " " << to_string(precision);
  }
}

}  // namespace
}  // namespace vkphong::test
