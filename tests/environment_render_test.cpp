// The environment light on the device against closed forms and the fp64
// quadrature reference (reference/environment.h), for every shading model and
// precision. The square of plane_scene.h faces the camera, lit by the
// environment alone (no lights, no constant ambient).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "bench/procedural.h"
#include "frame/environment_pass.h"
#include "gltf_writer.h"
#include "plane_scene.h"
#include "reference/environment.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

class EnvironmentRenderTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("environment");
  }
  RenderResult render_plane(const PlaneSetup& s, ShadingModel model, Precision precision,
                            std::shared_ptr<const EnvironmentMap> env, Scene* loaded = nullptr, bool aov = false) {
    Scene scene = load_gltf(write_plane_scene(s, dir_ + "/plane.gltf"));
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.shading = model;
    settings.precision = precision;
    settings.lights = LightsMode::Scene;  // the file's: none
    settings.environment = std::move(env);
    settings.aov = aov;
    RenderResult r = render(scene, settings);
    if (loaded) *loaded = std::move(scene);
    return r;
  }
  bool supported(Precision p) const {
    return p == Precision::Fp32 || (p == Precision::Fp16 ? ctx_->has_float16() : ctx_->has_float64());
  }
  std::string dir_;
};

PlaneSetup square(double n, const char* technique = "PHONG", bool tilted = false) {
  PlaneSetup s;
  s.width = 40;
  s.height = 30;
  s.tilted_normals = tilted;
  s.material = common_material(technique, {0, 0, 0}, {0.5f, 0.4f, 0.3f}, {0.3f, 0.4f, 0.5f}, n);
  return s;
}

// Relative tolerance per precision: fp32's SH of a constant carries the
// midpoint quadrature's l > 0 leakage (< 1e-4 of L on the 64x32 level,
// tests/environment_test.cpp) and fp32 sums over ~2k texels (~1e-6);
// fp16 stores the terms with an 11-bit mantissa (4.9e-4 relative per
// operation, a few operations: 3e-3).
double tolerance(Precision p) { return p == Precision::Fp16 ? 3e-3 : 5e-4; }

// The compute passes' buffer against the CPU: SH9 of the level they project
// (64 texels wide here: the map itself) as reference::sh9_project gives, to
// fp32 summation (1e-4 relative); every prefiltered texel of a constant map is L.
TEST_F(EnvironmentRenderTest, PrefilterBufferMatchesTheCpu) {
  EnvironmentMap map = neutral_environment(64);
  for (size_t i = 0; i < map.rgb.size(); i += 3) map.rgb[i + 2] *= 0.5f;  // a colour, so channels differ
  EnvironmentPass pass(*ctx_, &map);
  const glm::vec4* b = static_cast<const glm::vec4*>(pass.mapped());
  reference::Sh9 sh = reference::sh9_project(map);
  for (int k = 0; k < 9; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[k][c], sh[k][c], 1e-4 * std::abs(sh[0][c])) << k << " " << c;
  EXPECT_EQ(b[9].x, 64.0f);
  EXPECT_EQ(b[9].z, float(EnvironmentPass::level_count(64)));
  EnvironmentMap flat = constant_environment(64, glm::dvec3(0.25, 0.5, 2.0));
  EnvironmentPass constant(*ctx_, &flat);
  const glm::vec4* f = static_cast<const glm::vec4*>(constant.mapped());
  const int texels = (64 * 32 + 32 * 16 + 16 * 8 + 8 * 4);
  for (int i = 10; i < 10 + texels; ++i) ASSERT_NEAR(f[i].z, 2.0f, 1e-5f) << i;  // fp32 sums of ~400 weights
}

// A constant environment L: every covered pixel is kd L + ks L 2/(n + 1),
// whatever the normal and the view, in every model and precision.
TEST_F(EnvironmentRenderTest, ConstantEnvironmentIsExactInEveryModel) {
  const glm::dvec3 L(1.0, 2.0, 0.5);
  auto env = std::make_shared<const EnvironmentMap>(constant_environment(64, L));
  const double n = 15.0;
  const glm::dvec3 expected = glm::dvec3(0.5, 0.4, 0.3) * L + glm::dvec3(0.3, 0.4, 0.5) * L * (2.0 / (n + 1.0));
  for (ShadingModel model : kAllShadingModels)
    for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
      if (!supported(p)) continue;
      RenderResult r = render_plane(square(n, "PHONG", true), model, p, env);
      int covered = 0;
      double worst = 0.0;
      for (int y = 0; y < r.image.height; ++y)
        for (int x = 0; x < r.image.width; ++x) {
          if (r.image.at(x, y, 3) < 1.0f) continue;
          ++covered;
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(r.image.at(x, y, c) - expected[c]) / expected[c]);
        }
      EXPECT_GT(covered, 100) << to_string(model);
      EXPECT_LT(worst, tolerance(p)) << to_string(model) << " " << to_string(p);
    }
}

// Without an environment the term is absent (zero), not a stale buffer: the
// square is black with no lights and no ambient.
TEST_F(EnvironmentRenderTest, NoEnvironmentNoTerm) {
  RenderResult r = render_plane(square(15.0), ShadingModel::Phong, Precision::Fp32, nullptr);
  EXPECT_EQ(r.image.at(20, 15, 0), 0.0f);
  EXPECT_EQ(r.image.at(20, 15, 3), 1.0f);
}

// The neutral studio on the flat square, Phong per fragment and Blinn: GPU
// against the quadrature at every 4th pixel, each term from its AOV layer
// (environment_diffuse.*, environment_specular.*).
// Diffuse: SH9 is within 2.7% of the largest E/pi on this map
// (tests/environment_test.cpp), so |error| <= 0.027 max(E/pi) kd. Specular:
// the level of exponent (W/8)^2 = 16 (W = 32; n = 16 Phong and n = 64 Blinn
// sit exactly on it) holds the lobe over the map averaged in 8x8-texel blocks
// (0.8 of the lobe's width each), read bilinearly: measured 1.8% of the
// largest specular; bounded here by 4%.
TEST_F(EnvironmentRenderTest, NeutralStudioAgainstTheQuadrature) {
  auto env = std::make_shared<const EnvironmentMap>(neutral_environment(256));
  const double max_irradiance = reference::environment_irradiance(*env, {0, 1, 0}).x;
  for (auto [technique, n, blinn] : {std::tuple{"PHONG", 16.0, false}, std::tuple{"BLINN", 64.0, true}}) {
    PlaneSetup s = square(n, technique);
    RenderResult r = render_plane(s, ShadingModel::Phong, Precision::Fp32, env, nullptr, true);
    const int amb = r.image.channel_index("environment_diffuse.R"), spec = r.image.channel_index("environment_specular.R");
    ASSERT_GE(amb, 0);
    ASSERT_GE(spec, 0);
    const glm::dvec3 eye(0.0, 0.0, s.camera_distance);
    const double t = std::tan(s.yfov / 2.0), aspect = double(s.width) / s.height;
    double worst_diffuse = 0.0, worst_specular = 0.0, largest_specular = 0.0;
    int checked = 0;
    for (int y = 1; y < s.height; y += 4)
      for (int x = 1; x < s.width; x += 4) {
        if (r.image.at(x, y, 3) < 1.0f) continue;
        glm::dvec3 dir(t * aspect * (2.0 * (x + 0.5) / s.width - 1.0), t * (1.0 - 2.0 * (y + 0.5) / s.height), -1.0);
        glm::dvec3 P = eye + dir * s.camera_distance;  // the square lies in z = 0
        glm::dvec3 V = glm::normalize(eye - P);
        reference::EnvironmentTerms e = reference::environment_terms(*env, {0, 0, 1}, V, {0.5, 0.4, 0.3},
                                                                     {0.3, 0.4, 0.5}, n, blinn, 1.0);
        for (int c = 0; c < 3; ++c) {
          worst_diffuse = std::max(worst_diffuse, std::abs(r.image.at(x, y, amb + c) - e.diffuse[c]));
          worst_specular = std::max(worst_specular, std::abs(r.image.at(x, y, spec + c) - e.specular[c]));
          largest_specular = std::max(largest_specular, e.specular[c]);
        }
        ++checked;
      }
    EXPECT_GT(checked, 20);
    EXPECT_LT(worst_diffuse, 0.027 * max_irradiance * 0.5) << technique;
    EXPECT_LT(worst_specular, 0.04 * largest_specular) << technique;
    std::printf("%s n=%g: diffuse |GPU - quadrature| %.4f (bound %.4f), specular %.4f of the largest %.4f\n",
                technique, n, worst_diffuse, 0.027 * max_irradiance * 0.5, worst_specular, largest_specular);
  }
}

// A rotation of the environment rotates what the surface reflects: a bright
// red patch on the horizon at -X (azimuth -90 degrees) lies edge-on to the
// square (normal +Z) and adds nothing; turned by 90 degrees it lies at +Z,
// in front of the square, where the camera's reflection about the normal
// points. GPU against the quadrature of each rotated map. A compact bright
// source is both approximations' worst case: SH9 rings (measured 5.5% of the
// largest E/pi; bound 12%), and the level of exponent 4 (16x8 texels of 22.5
// degrees, 0.8 of the lobe's width) spreads the 8x8-texel patch over a texel
// and bilinear reads blur it further, lowering the lobe's peak (measured 19%
// low at the patch; bound 25%, against 4% on the smooth studio above).
TEST_F(EnvironmentRenderTest, RotationTurnsTheReflection) {
  EnvironmentMap map = neutral_environment(128);
  for (int y = 28; y < 36; ++y)
    for (int x = 28; x < 36; ++x) map.rgb[(size_t(y) * 128 + x) * 3] = 40.0f;  // red, around -X
  const double max_irradiance = reference::environment_irradiance(transform_environment(map, 90.0, 1.0), {0, 0, 1}).x;
  double previous_red = -1.0;
  for (double degrees : {0.0, 90.0}) {
    auto env = std::make_shared<const EnvironmentMap>(transform_environment(map, degrees, 1.0));
    PlaneSetup s = square(4.0);
    RenderResult r = render_plane(s, ShadingModel::Phong, Precision::Fp32, env, nullptr, true);
    const int amb = r.image.channel_index("environment_diffuse.R"), spec = r.image.channel_index("environment_specular.R");
    const glm::dvec3 eye(0.0, 0.0, s.camera_distance);
    const double t = std::tan(s.yfov / 2.0), aspect = double(s.width) / s.height;
    const int x = 20, y = 15;
    glm::dvec3 dir(t * aspect * (2.0 * (x + 0.5) / s.width - 1.0), t * (1.0 - 2.0 * (y + 0.5) / s.height), -1.0);
    glm::dvec3 V = glm::normalize(eye - (eye + dir * s.camera_distance));
    reference::EnvironmentTerms e =
        reference::environment_terms(*env, {0, 0, 1}, V, {0.5, 0.4, 0.3}, {0.3, 0.4, 0.5}, 4.0, false, 1.0);
    EXPECT_NEAR(r.image.at(x, y, amb), e.diffuse.x, 0.12 * max_irradiance * 0.5) << degrees;
    std::printf("rotation %g: diffuse GPU %.4f quadrature %.4f, specular GPU %.4f quadrature %.4f\n", degrees,
                r.image.at(x, y, amb), e.diffuse.x, r.image.at(x, y, spec), e.specular.x);
    EXPECT_NEAR(r.image.at(x, y, spec), e.specular.x, 0.25 * e.specular.x + 1e-3) << degrees;
    if (previous_red >= 0.0) {
      EXPECT_GT(r.image.at(x, y, 0), previous_red * 1.5);  // turned into view
    }
    previous_red = r.image.at(x, y, 0);
  }
}

// The environment's two layers with a light and a constant ambient beside
// them, in every model and precision: the seven term layers sum to the beauty
// (fp32 sums of seven terms and one subtraction, environment_layers.h: ulps,
// bounded by 1e-5 as LightingModelTest's five), and they are the right terms:
// without the light and the ambient, the ambient, diffuse and specular layers
// are 0 and the environment's layers are the whole image (same bound).
TEST_F(EnvironmentRenderTest, EnvironmentLayersSumToTheBeautyInEveryModelAndPrecision) {
  auto env = std::make_shared<const EnvironmentMap>(neutral_environment(64));
  const char* layers[] = {"emission",    "ambient",  "diffuse", "specular", "transmitted", "environment_diffuse",
                          "environment_specular"};
  for (bool lit : {true, false})
    for (ShadingModel model : kAllShadingModels)
      for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
        if (!supported(p) || (!lit && p != Precision::Fp32)) continue;  // CI's budget: one precision suffices there
        PlaneSetup s = square(15.0, "PHONG", true);
        if (lit) {
          s.ambient = {0.2, 0.25, 0.3};
          s.lights.push_back({{{"type", "point"}, {"intensity", 2.0}}, {{"translation", {0.4, 0.6, 1.2}}}});
        }
        const Image img = render_plane(s, model, p, env, nullptr, true).image;
        double worst = 0.0, largest_lit_term = 0.0;
        int covered = 0;
        for (int y = 0; y < img.height; ++y)
          for (int x = 0; x < img.width; ++x) {
            if (img.at(x, y, 3) == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) {
              double sum = 0.0;
              for (const char* l : layers) {
                const int i = img.channel_index(std::string(l) + "." + "RGB"[c]);
                ASSERT_GE(i, 0) << l;
                sum += img.at(x, y, i);
              }
              const double beauty = img.at(x, y, c);
              worst = std::max(worst, std::abs(sum - beauty) / std::max(beauty, 1e-6));
              for (const char* l : {"ambient", "diffuse", "specular"})
                largest_lit_term = std::max(largest_lit_term, double(img.at(x, y, img.channel_index(std::string(l) + "." + "RGB"[c]))));
            }
          }
        EXPECT_GT(covered, 100);
        EXPECT_LT(worst, 1e-5) << to_string(model) << " " << to_string(p) << (lit ? " lit" : " environment only");
        if (lit) EXPECT_GT(largest_lit_term, 0.05) << to_string(model);
        else EXPECT_LT(largest_lit_term, 1e-6) << to_string(model) << " " << to_string(p);
      }
}

// The neutral studio on the flat square against the quadrature in every model
// and precision (the test above: Phong, fp32, both lobes). The normal is
// constant, so E(N) is one value for every vertex and fragment: the diffuse
// bound is SH9's 2.7% of the largest E/pi, plus fp16's rounding of the terms
// (3e-3 relative, tolerance()). The reflection varies with V across the
// square; the models that evaluate it per vertex or per triangle interpolate
// it over the 3x3 grid's cells (0.67 units at 2.5: V turns by ~15 degrees a
// cell): measured (printed) 13.9% of the largest specular for flat (one
// value per triangle, at its centroid), 3.4% for gouraud and hybrid (per
// vertex), bounded by 16% and 6%; per-fragment models (phong,
// reduced-normals: 1.9%; fast-phong's quadratic: 1.4%) keep the 4% of the
// test above.
TEST_F(EnvironmentRenderTest, NeutralStudioAgainstTheQuadratureInEveryModelAndPrecision) {
  auto env = std::make_shared<const EnvironmentMap>(neutral_environment(256));
  const double max_irradiance = reference::environment_irradiance(*env, {0, 1, 0}).x;
  const double n = 16.0;
  PlaneSetup s = square(n);
  const glm::dvec3 eye(0.0, 0.0, s.camera_distance);
  const double t = std::tan(s.yfov / 2.0), aspect = double(s.width) / s.height;
  for (ShadingModel model : kAllShadingModels)
    for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
      if (!supported(p)) continue;
      const Image img = render_plane(s, model, p, env, nullptr, true).image;
      const int amb = img.channel_index("environment_diffuse.R"), spec = img.channel_index("environment_specular.R");
      ASSERT_GE(amb, 0);
      ASSERT_GE(spec, 0);
      double worst_diffuse = 0.0, worst_specular = 0.0, largest_specular = 0.0;
      int checked = 0;
      for (int y = 1; y < s.height; y += 4)
        for (int x = 1; x < s.width; x += 4) {
          if (img.at(x, y, 3) < 1.0f) continue;
          glm::dvec3 dir(t * aspect * (2.0 * (x + 0.5) / s.width - 1.0), t * (1.0 - 2.0 * (y + 0.5) / s.height), -1.0);
          glm::dvec3 V = glm::normalize(-dir);
          reference::EnvironmentTerms e =
              reference::environment_terms(*env, {0, 0, 1}, V, {0.5, 0.4, 0.3}, {0.3, 0.4, 0.5}, n, false, 1.0);
          for (int c = 0; c < 3; ++c) {
            worst_diffuse = std::max(worst_diffuse, std::abs(img.at(x, y, amb + c) - e.diffuse[c]));
            worst_specular = std::max(worst_specular, std::abs(img.at(x, y, spec + c) - e.specular[c]));
            largest_specular = std::max(largest_specular, e.specular[c]);
          }
          ++checked;
        }
      const ShadingModelInfo& info = shading_model_info(model);
      const double share = model == ShadingModel::Flat                                      ? 0.16
                           : model == ShadingModel::Gouraud || model == ShadingModel::Hybrid ? 0.06
                                                                                             : 0.04;
      const double diffuse_bound = (0.027 + tolerance(p)) * max_irradiance * 0.5;
      const double specular_bound = share * largest_specular;
      EXPECT_GT(checked, 20);
      EXPECT_LT(worst_diffuse, diffuse_bound) << info.name << " " << to_string(p);
      EXPECT_LT(worst_specular, specular_bound) << info.name << " " << to_string(p);
      std::printf("%-15s %s: diffuse %.4f (bound %.4f), specular %.2f%% of the largest (bound %.0f%%)\n",
                  to_string(model), to_string(p), worst_diffuse, diffuse_bound,
                  100.0 * worst_specular / largest_specular, 100.0 * specular_bound / largest_specular);
    }
}

// A mirror sphere seen from above (+Y, looking down the rotation axis):
// turning the environment by 90 degrees about +Y turns the image by 90
// degrees about its centre, exactly, since the UV sphere (64 slices), the
// square image and the equirectangular grid (a quarter turn is a shift by
// W/4 texels, at every prefilter level) are all symmetric under it. With
// +90 (-Z to -X, docs/scene-format.md) and the image's right +X and up -Z,
// pixel (c, r) of the turned render is pixel (N-1-r, c) of the first.
// What remains is fp32 rounding of the vertices, the interpolation and the
// summation order, which a mirror (Phong, n = 1000: the top level) turns
// into direction errors of ~1e-6 rad, against texels of 0.025 rad and
// patches 40x the studio: measured 6e-6 of the largest pixel (printed),
// bound 1e-4. The same images compared without the turn differ by ~the
// largest pixel (checked: the test can fail).
TEST_F(EnvironmentRenderTest, RotatingTheEnvironmentRotatesTheMirrorSphere) {
  EnvironmentMap map = neutral_environment(256);
  auto patch = [&](int x0, int y0, int channel) {
    for (int y = y0; y < y0 + 10; ++y)
      for (int x = x0; x < x0 + 10; ++x) map.rgb[(size_t(y) * 256 + x) * 3 + channel] = 40.0f;
  };
  patch(60, 50, 0);   // red, near -X, below the horizon
  patch(120, 30, 1);  // green, near -Z, above it
  bench::ProceduralSpec spec;
  spec.triangles = 3968;  // 32 stacks, 64 slices
  spec.lights = 0;
  Scene scene = bench::make_procedural_scene(spec);
  scene.lights.clear();
  scene.ambient = glm::dvec3(0.0);
  Material& m = scene.materials[0];
  m.ambient = m.diffuse = glm::dvec3(0.0);
  m.shininess = 1000.0;
  m.specular = glm::dvec3((m.shininess + 1.0) / 2.0);  // the lobe's 2/(n+1) undone: a mirror reflects L
  Camera& c = scene.cameras[0];
  c.camera_to_world = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 1, 0, 0),
                                 glm::dvec4(0, 4, 0, 1));  // at +Y, looking down -Y, up -Z
  const int N = 64;
  RenderSettings settings;
  settings.width = settings.height = N;
  settings.lights = LightsMode::Scene;
  for (ShadingModel model : {ShadingModel::Phong, ShadingModel::Gouraud}) {
    settings.shading = model;
    settings.environment = std::make_shared<const EnvironmentMap>(map);
    const Image a = render(scene, settings).image;
    settings.environment = std::make_shared<const EnvironmentMap>(transform_environment(map, 90.0, 1.0));
    const Image b = render(scene, settings).image;
    double largest = 0.0, turned = 0.0, unturned = 0.0;
    int compared = 0;
    for (int r = 1; r + 1 < N; ++r)
      for (int col = 1; col + 1 < N; ++col) {
        bool inside = true;  // away from the silhouette, whose edge pixels rasterise asymmetrically
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc)
            inside = inside && a.at(col + dc, r + dr, 3) == 1.0f && a.at(N - 1 - (r + dr), col + dc, 3) == 1.0f;
        if (!inside) continue;
        ++compared;
        for (int k = 0; k < 3; ++k) {
          largest = std::max(largest, double(a.at(col, r, k)));
          turned = std::max(turned, double(std::abs(b.at(col, r, k) - a.at(N - 1 - r, col, k))));
          unturned = std::max(unturned, double(std::abs(b.at(col, r, k) - a.at(col, r, k))));
        }
      }
    std::printf("%s: largest %.3f, |turned render - turned image| %.2e, without the turn %.3f, %d pixels\n",
                to_string(model), largest, turned, unturned, compared);
    EXPECT_GT(compared, 1000);
    EXPECT_GT(largest, 20.0);  // the patches (40) are in view; the studio is at most 6
    EXPECT_LT(turned, 1e-4 * largest) << to_string(model);
    EXPECT_GT(unturned, 0.1 * largest) << to_string(model);
  }
}

// Without an environment an --aov image has no environment layers.
TEST_F(EnvironmentRenderTest, NoEnvironmentNoEnvironmentLayers) {
  const Image img = render_plane(square(15.0), ShadingModel::Phong, Precision::Fp32, nullptr, nullptr, true).image;
  EXPECT_GE(img.channel_index("ambient.R"), 0);
  EXPECT_LT(img.channel_index("environment_diffuse.R"), 0);
  EXPECT_LT(img.channel_index("environment_specular.R"), 0);
}

}  // namespace
}  // namespace vkphong::test
