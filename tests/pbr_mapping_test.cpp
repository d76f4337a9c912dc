// The derived pbr -> Phong mapping (scene/pbr_mapping.h, docs/scene-format.md)
// against the fp64 integration of the glTF BRDF (reference/gltf_brdf.h): what
// the model computes with the mapped coefficients (reference::shade, the CPU
// twin of the shaders) is compared with what glTF's BRDF reflects under the
// same light. The measures and tolerances are those the doc states.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "reference/gltf_brdf.h"
#include "reference/lighting.h"
#include "scene/pbr_mapping.h"

namespace vkphong::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

Material mapped(const PbrSurface& s) {
  const PhongFromPbr p = phong_from_metallic_roughness(s.base, s.metallic, s.roughness);
  Material m;
  m.ambient = p.ambient;
  m.diffuse = p.diffuse;
  m.specular = p.specular;
  m.specular_tinted = p.specular_tinted;
  m.ambient_per_specular = p.ambient_per_specular;
  m.shininess = p.shininess;
  m.specular_model = SpecularModel::Blinn;
  return m;
}

glm::dvec3 direction(double degrees, double azimuth_degrees = 0.0) {
  const double t = degrees * kPi / 180.0, p = azimuth_degrees * kPi / 180.0;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

// The model's reflected radiance towards V (the lit terms, no ambient) under a
// directional light of Il = 1 from L, at a point with N = +Z.
double model_radiance(const Material& m, const glm::dvec3& L, const glm::dvec3& V) {
  Light light;
  light.type = LightType::Directional;
  light.direction = -L;
  light.intensity = glm::dvec3(1.0);
  SurfacePoint point;
  const LightingTerms t = shade(m, {light}, glm::dvec3(0.0), point, V);
  return (t.diffuse + t.specular).x;
}

// What the model reflects of uniform light seen from V: the integral of its
// radiance per unit Il over the light's directions, / pi (Il = E / pi).
double model_albedo(const Material& m, const glm::dvec3& V, int rings) {
  return cosine_weighted_integral([&](const glm::dvec3& L) { return glm::dvec3(model_radiance(m, L, V) / (kPi * L.z)); },
                                  rings).x;
}

const PbrSurface kRoughMetal{glm::dvec3(1.0), 1.0, 1.0};
const PbrSurface kSmoothMetal{glm::dvec3(1.0), 1.0, 0.2};
const PbrSurface kDielectric{glm::dvec3(1.0), 0.0, 0.5};
// Rings that resolve the r = 0.2 lobe (its width ~0.08 rad in L) to ~1e-3
// (400 and 1000 rings agree to 1e-4).
constexpr int kRings = 400;

TEST(PbrMapping, LobeAlbedoFitIsTheIntegral) {
  // E(r): white metal (F = 1) seen head on; the fit's stated error 0.0012.
  for (double r = 0.2; r <= 1.0001; r += 0.1) {
    const double integral = gltf_directional_albedo({glm::dvec3(1.0), 1.0, r}, {0, 0, 1}, kRings).x;
    EXPECT_NEAR(pbr_lobe_albedo(r), integral, 0.002) << "roughness " << r;
  }
}

TEST(PbrMapping, HeadOnEnergyAndAmbientMatchGltf) {
  for (const PbrSurface& s : {kRoughMetal, kSmoothMetal, kDielectric}) {
    const Material m = mapped(s);
    const double gltf = gltf_directional_albedo(s, {0, 0, 1}, kRings).x;
    const double model = model_albedo(m, {0, 0, 1}, kRings);
    std::printf("metallic %.1f roughness %.1f: head-on albedo glTF %.4f, model %.4f, ambient %.4f\n", s.metallic,
                s.roughness, gltf, model, m.ambient.x);
    EXPECT_NEAR(model, gltf, 0.01);
    EXPECT_NEAR(m.ambient.x, gltf, 0.005);
  }
}

TEST(PbrMapping, NeverReflectsMoreThanItReceives) {
  for (double metallic : {0.0, 1.0})
    for (double r : {0.4, 0.7, 1.0})
      for (double view : {0.0, 45.0, 80.0}) {
        const double albedo = model_albedo(mapped({glm::dvec3(1.0), metallic, r}), direction(view), 100);
        EXPECT_LE(albedo, 1.0 + 1e-3) << "metallic " << metallic << " roughness " << r << " view " << view;
      }
}

// Radiance along the mirror direction (L and V at +-theta): the lobe's peak.
// Matched at normal incidence; off it the model lacks glTF's 1/(N.V) (its
// highlight keeps the head-on height), so the ratio falls as ~N.V / G.
TEST(PbrMapping, PeakRadianceMatchesHeadOn) {
  for (const PbrSurface& s : {kSmoothMetal, kDielectric}) {
    const Material m = mapped(s);
    for (double theta : {0.0, 30.0, 60.0}) {
      const glm::dvec3 L = direction(theta), V = direction(theta, 180.0);
      const double gltf = gltf_radiance(s, L, V, 1.0).x, model = model_radiance(m, L, V);
      std::printf("metallic %.1f roughness %.1f mirror %2.0f deg: glTF %.4f model %.4f (ratio %.3f)\n", s.metallic,
                  s.roughness, theta, gltf, model, model / gltf);
      if (theta == 0.0) EXPECT_NEAR(model / gltf, 1.0, 0.025);
      else EXPECT_LE(model / gltf, 1.0);
    }
  }
}

// The rough metal's lobe (n = 0) is uniform: its radiance is the same for every
// lit direction, glTF's falls with N.L through Smith's masking. The fit keeps
// the energy; the radiance head on is E(1)/2 where glTF's is 1/4.
TEST(PbrMapping, RoughMetalRadianceIsFlat) {
  const Material m = mapped(kRoughMetal);
  double worst = 0.0;
  for (double light : {0.0, 30.0, 60.0, 80.0}) {
    const glm::dvec3 L = direction(light), V(0, 0, 1);
    const double gltf = gltf_radiance(kRoughMetal, L, V, 1.0).x, model = model_radiance(m, L, V);
    std::printf("rough metal, view 0, light %2.0f deg: glTF %.4f model %.4f\n", light, gltf, model);
    EXPECT_NEAR(model, pbr_lobe_scale(1.0), 1e-12);
    worst = std::max(worst, std::abs(model - gltf));
  }
  EXPECT_LT(worst, 0.11);  // |0.1535 - 0.25| = 0.097 head on, |0.1535 - 0.071| at 80 deg
}

// Spec-gloss follows the same derivation: a metal-rough material and its
// spec-gloss twin (metal: diffuse 0, specular = base; dielectric: diffuse =
// base, specular 0.04; glossiness 1 - roughness) map to the same kd, ks, n and
// ambient, where the old ambient max(kd, ks) put the specular factor into it.
TEST(PbrMapping, SpecularGlossinessTwinsMapAlike) {
  const glm::dvec3 c(0.8, 0.5, 0.2);
  for (double r : {0.0, 0.3, 0.6, 1.0}) {
    const PhongFromPbr metal = phong_from_metallic_roughness(c, 1.0, r);
    const PhongFromPbr metal_sg = phong_from_specular_glossiness(glm::dvec3(0.0), c, 1.0 - r);
    const PhongFromPbr dielectric = phong_from_metallic_roughness(c, 0.0, r);
    const PhongFromPbr dielectric_sg = phong_from_specular_glossiness(c, glm::dvec3(0.04), 1.0 - r);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(metal_sg.ambient[k], metal.ambient[k], 1e-12);
      EXPECT_NEAR(metal_sg.specular[k], metal.specular[k], 1e-9 * metal.specular[k]);
      EXPECT_NEAR(dielectric_sg.ambient[k], dielectric.ambient[k], 1e-12);
      EXPECT_NEAR(dielectric_sg.diffuse[k], dielectric.diffuse[k], 1e-12);
      EXPECT_NEAR(dielectric_sg.specular[k], dielectric.specular[k], 1e-9 * dielectric.specular[k]);
    }
    EXPECT_NEAR(metal_sg.shininess, metal.shininess, 1e-9 * metal.shininess);
    EXPECT_LE(metal_sg.ambient.x, c.x * pbr_lobe_albedo(r) + 1e-12);  // F0 E(r), not max(kd, ks) = c
  }
}

}  // namespace
}  // namespace vkphong::reference
