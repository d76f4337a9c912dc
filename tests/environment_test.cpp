// The environment light's CPU side: maps, the neutral studio, rotation, the
// quadrature reference's closed forms and the SH9 approximation's error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "image/environment_map.h"
#include "image/exr.h"
#include "reference/environment.h"
#include "scene/environment.h"
#include "util/error.h"

namespace vkphong {
namespace {

constexpr double kPi = 3.14159265358979323846;

EnvironmentMap one_texel(int width, int x, int y, double value) {
  EnvironmentMap map = constant_environment(width, glm::dvec3(0.0));
  for (int c = 0; c < 3; ++c) map.rgb[(static_cast<size_t>(y) * width + x) * 3 + c] = static_cast<float>(value);
  return map;
}

glm::dvec3 texel_direction(const EnvironmentMap& map, int x, int y) {
  return environment_direction((x + 0.5) / map.width, (y + 0.5) / map.height);
}

TEST(EnvironmentMap, DirectionConventionRoundTrips) {
  EXPECT_NEAR(glm::length(environment_direction(0.5, 0.5) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(environment_direction(0.75, 0.5) - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(environment_direction(0.3, 0.0).y, 1.0, 1e-12);
  for (double u : {0.1, 0.4, 0.9})
    for (double v : {0.2, 0.5, 0.8}) {
      glm::dvec2 uv = environment_uv(environment_direction(u, v));
      EXPECT_NEAR(uv.x, u, 1e-12);
      EXPECT_NEAR(uv.y, v, 1e-12);
    }
}

TEST(EnvironmentMap, SolidAnglesSumToTheSphere) {
  double sum = 0.0;
  for (int y = 0; y < 16; ++y) sum += 32 * environment_texel_solid_angle(16, 32, y);
  EXPECT_NEAR(sum, 4.0 * kPi, 1e-12);
}

// A constant environment L: E/pi = L and the lobe (1/pi) int cos^m = L 2/(m+1),
// up to the midpoint quadrature's error, O(m h^2) for texel angle h: 1e-4 for
// the cosine at 128x64 (h = 2.8 degrees), 0.32% for m = 32 (measured), so 5e-3.
TEST(EnvironmentReference, ConstantEnvironmentClosedForm) {
  EnvironmentMap map = constant_environment(128, glm::dvec3(0.5, 1.0, 2.0));
  for (glm::dvec3 N : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, 2, -3)), glm::dvec3(0, 0, -1)}) {
    glm::dvec3 e = reference::environment_irradiance(map, N);
    EXPECT_NEAR(e.x, 0.5, 1e-3 * 0.5);
    EXPECT_NEAR(e.z, 2.0, 1e-3 * 2.0);
    for (double m : {0.0, 1.0, 8.0, 32.0}) {
      glm::dvec3 s = reference::environment_lobe(map, N, m);
      EXPECT_NEAR(s.y, reference::environment_lobe_weight(m), 5e-3 * reference::environment_lobe_weight(m)) << m;
    }
  }
}

// One bright texel is a directional light of intensity L Omega / pi from its centre.
TEST(EnvironmentReference, OneTexelIsADirectionalLight) {
  EnvironmentMap map = one_texel(64, 40, 9, 100.0);
  glm::dvec3 w = texel_direction(map, 40, 9);
  double intensity = 100.0 * environment_texel_solid_angle(32, 64, 9) / kPi;
  glm::dvec3 N = glm::normalize(w + glm::dvec3(0.3, -0.2, 0.1));
  EXPECT_NEAR(reference::environment_irradiance(map, N).x, intensity * glm::dot(N, w), 1e-12);
  EXPECT_NEAR(reference::environment_lobe(map, N, 20.0).y, intensity * std::pow(glm::dot(N, w), 20.0), 1e-12);
  EXPECT_EQ(reference::environment_irradiance(map, -w).x, 0.0);
}

TEST(EnvironmentReference, TermsUseTheReflectedViewAndTheBlinnEquivalent) {
  EnvironmentMap map = one_texel(64, 20, 10, 50.0);
  glm::dvec3 w = texel_direction(map, 20, 10);
  glm::dvec3 N = glm::normalize(w + glm::dvec3(0, 0.4, 0));
  glm::dvec3 V = 2.0 * glm::dot(N, w) * N - w;  // the mirror direction of w
  reference::EnvironmentTerms phong = reference::environment_terms(map, N, V, glm::dvec3(0.2), glm::dvec3(0.5), 40.0, false, 0.5);
  reference::EnvironmentTerms blinn = reference::environment_terms(map, N, V, glm::dvec3(0.2), glm::dvec3(0.5), 160.0, true, 0.5);
  double intensity = 50.0 * environment_texel_solid_angle(32, 64, 10) / kPi;
  EXPECT_NEAR(phong.specular.x, 0.5 * intensity, 1e-9);  // R = w exactly: cos^m = 1
  EXPECT_NEAR(blinn.specular.x, phong.specular.x, 1e-12);
  EXPECT_NEAR(phong.diffuse.x, 0.5 * 0.2 * intensity * glm::dot(N, w), 1e-12);
}

// SH9 against the quadrature on the neutral studio: Ramamoorthi & Hanrahan
// bound the l <= 2 truncation of the clamped cosine at ~3% of the irradiance's
// range for smooth lighting; the neutral key is a 30-degree cap, measured here
// at 2.7% of the largest E/pi over 200 normals (the worst normal).
TEST(EnvironmentReference, Sh9HoldsLambertOnTheNeutralStudio) {
  EnvironmentMap map = neutral_environment(128);
  reference::Sh9 sh = reference::sh9_project(map);
  double largest = reference::environment_irradiance(map, {0, 1, 0}).x, worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    double z = 1.0 - 2.0 * (i + 0.5) / 200, r = std::sqrt(1.0 - z * z), phi = i * 2.399963229728653;
    glm::dvec3 N(r * std::cos(phi), z, r * std::sin(phi));
    worst = std::max(worst, std::abs(reference::sh9_irradiance(sh, N).x - reference::environment_irradiance(map, N).x));
  }
  EXPECT_LT(worst, 0.03 * largest);
  std::printf("neutral studio: SH9 worst |error| %.4f of max E/pi %.4f (%.2f%%)\n", worst, largest, 100 * worst / largest);
}

TEST(EnvironmentReference, Sh9OfAConstantIsExact) {
  EnvironmentMap map = constant_environment(64, glm::dvec3(0.7));
  reference::Sh9 sh = reference::sh9_project(map);
  for (glm::dvec3 N : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, -1, 2))})
    EXPECT_NEAR(reference::sh9_irradiance(sh, N).x, 0.7, 1e-3);
}

// Turning by 360/W degrees moves each texel one column; 90 degrees turns -Z to -X.
TEST(EnvironmentMap, RotationTurnsAboutY) {
  EnvironmentMap map = one_texel(64, 32, 16, 1.0);  // just right of -Z, at the horizon
  EnvironmentMap turned = transform_environment(map, 90.0, 2.0);
  int found = -1;
  for (int x = 0; x < 64; ++x)
    if (turned.texel(x, 16).x > 0) found = x;
  ASSERT_GE(found, 0);
  EXPECT_EQ(turned.texel(found, 16).x, 2.0);
  glm::dvec3 before = texel_direction(map, 32, 16), after = texel_direction(turned, found, 16);
  glm::dvec3 expected(before.x * 0.0 + before.z * 1.0, before.y, -before.x * 1.0 + before.z * 0.0);
  EXPECT_NEAR(glm::length(after - expected), 0.0, 1e-12);
}

TEST(EnvironmentMap, ReadsExrAndHdrAndRefusesBadFiles) {
  std::string exr = testing::TempDir() + "env_test.exr";
  Image image{4, 2, {"R", "G", "B"}, std::vector<float>(24, 0.25f)};
  image.pixels[0] = 3.0f;
  write_exr(exr, image, {});
  EnvironmentMap map = load_environment_map(exr);
  EXPECT_EQ(map.width, 4);
  EXPECT_EQ(map.texel(0, 0).x, 3.0);

  std::string hdr = testing::TempDir() + "env_test.hdr";
  {
    std::ofstream out(hdr, std::ios::binary);
    out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
    for (int i = 0; i < 8; ++i) out << char(128) << char(64) << char(32) << char(129);  // (1, 0.5, 0.25)
  }
  map = load_environment_map(hdr);
  EXPECT_EQ(map.height, 2);
  EXPECT_NEAR(map.texel(3, 1).y, 0.5, 1e-6);

  std::string bad = testing::TempDir() + "env_test.txt";
  std::ofstream(bad) << "not an image";
  EXPECT_THROW(load_environment_map(bad), Error);
  EXPECT_THROW(load_environment_map(testing::TempDir() + "missing.exr"), Error);
  Image square{4, 4, {"R", "G", "B"}, std::vector<float>(48, 1.0f)};
  write_exr(exr, square, {});
  EXPECT_THROW(load_environment_map(exr), Error);
}

TEST(EnvironmentSettings, SourcesAndDescription) {
  EnvironmentSettings s;
  s.source = parse_environment_source("neutral", s.path);
  EXPECT_EQ(describe_environment(s), "neutral");
  EXPECT_TRUE(resolve_environment(s).has_value());
  s.intensity = 0.0;
  EXPECT_FALSE(resolve_environment(s).has_value());
  s.source = parse_environment_source("none", s.path);
  EXPECT_FALSE(resolve_environment(s).has_value());
  EXPECT_THROW(parse_environment_source("", s.path), Error);
}

}  // namespace
}  // namespace vkphong
