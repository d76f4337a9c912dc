// Tests of the CPU reference lighting (renderer/reference/lighting.h). Every
// expected value is derived by hand in the comment next to it; the geometry is
// kept simple (N = +Z at the origin unless said otherwise) so the derivations
// stay short.
#include "reference/lighting.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace vkphong::reference {
namespace {

constexpr double kEps = 1e-12;
const double kInvSqrt2 = 1.0 / std::sqrt(2.0);
const glm::dvec3 kUp{0, 0, 1};
const glm::dvec3 kOrigin{0, 0, 0};

bool is_finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = kEps) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// A directional light whose L (surface towards light) is `to_light`.
Light directional_towards(const glm::dvec3& to_light, glm::dvec3 intensity = glm::dvec3(1.0)) {
  Light light;
  light.type = LightType::Directional;
  light.direction = -glm::normalize(to_light);
  light.intensity = intensity;
  return light;
}

Light point_at(const glm::dvec3& position, glm::dvec3 intensity = glm::dvec3(1.0)) {
  Light light;
  light.type = LightType::Point;
  light.position = position;
  light.intensity = intensity;
  return light;
}

// A spot at (0,0,1) pointing down -Z; its cone angles are set by each test.
Light spot_down(double inner, double outer) {
  Light light;
  light.type = LightType::Spot;
  light.position = {0, 0, 1};
  light.direction = {0, 0, -1};
  light.inner_cone_angle = inner;
  light.outer_cone_angle = outer;
  return light;
}

// The L (surface towards light) that makes cd = dot((0,0,-1), -L) exactly `cd`:
// -L = (sqrt(1-cd^2), 0, -cd), and the dot product is (-1)(-cd) = cd with no rounding.
glm::dvec3 L_for_spot_cosine(double cd) { return -glm::dvec3(std::sqrt(1.0 - cd * cd), 0.0, -cd); }

Material material_with(glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double shininess,
                       SpecularModel model = SpecularModel::Blinn) {
  Material m;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  m.specular_model = model;
  return m;
}

SurfacePoint point_up() { return SurfacePoint{kOrigin, kUp, glm::dvec4(1.0)}; }

// ---------------------------------------------------------------- each term alone

TEST(ReferenceTerms, EmissionIsTheMaterialEmission) {
  Material m;
  m.emission = {0.1, 0.2, 0.3};
  // No lights, no ambient: everything but emission is 0; total = emission.
  const LightingTerms t = shade(m, {}, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(t.emission, {0.1, 0.2, 0.3});
  expect_near(t.ambient + t.diffuse + t.specular, glm::dvec3(0.0));
  expect_near(t.total(), {0.1, 0.2, 0.3});
}

TEST(ReferenceTerms, AmbientIsSceneAmbientTimesKa) {
  const Material m = material_with({0.2, 0.4, 0.6}, glm::dvec3(0.0), glm::dvec3(0.0), 1.0);
  // Ia * ka = 0.5 * (0.2, 0.4, 0.6) = (0.1, 0.2, 0.3), independent of lights.
  const LightingTerms t = shade(m, {}, glm::dvec3(0.5), point_up(), {0, 0, 5});
  expect_near(t.ambient, {0.1, 0.2, 0.3});
}

TEST(ReferenceTerms, DiffuseAt45Degrees) {
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.5), glm::dvec3(0.0), 1.0);
  // N = (0,0,1), L at 45 deg = (1/sqrt2, 0, 1/sqrt2): N.L = 1/sqrt2.
  // Il * kd * N.L = 2 * 0.5 * 1/sqrt2 = 1/sqrt2 per channel.
  const Light light = directional_towards({1, 0, 1}, glm::dvec3(2.0));
  const LightingTerms t = shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(t.diffuse, glm::dvec3(kInvSqrt2));
  expect_near(t.specular, glm::dvec3(0.0));
}

TEST(ReferenceTerms, DiffuseIsZeroFromBehind) {
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0), 1.0);
  // L = (0,0,-1): N.L = -1, max(N.L, 0) = 0, and no highlight either.
  const LightingTerms t = shade(m, {directional_towards({0, 0, -1})}, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(t.diffuse, glm::dvec3(0.0));
  expect_near(t.specular, glm::dvec3(0.0));
}

TEST(ReferenceTerms, SpecularHeadOnIsKsTimesIl) {
  // L = V = N: R = 2N - N = N, R.V = 1; H = N, N.H = 1; 1^n = 1 for both models.
  // specular = Il * ks = 2 * (0.25, 0.5, 1) = (0.5, 1, 2).
  for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
    const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), {0.25, 0.5, 1.0}, 50.0, model);
    const LightingTerms t = shade(m, {directional_towards(kUp, glm::dvec3(2.0))}, glm::dvec3(0.0), point_up(),
                                  {0, 0, 3});
    expect_near(t.specular, {0.5, 1.0, 2.0});
    expect_near(t.diffuse, glm::dvec3(0.0));
  }
}

TEST(ReferenceTerms, PointLightIsAttenuatedByInverseSquare) {
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), 1.0);
  // Light at (0,0,2) over the origin: L = N, d = 2, f = 1/4; diffuse = 8 * 1/4 * 1 = 2.
  const LightingTerms t = shade(m, {point_at({0, 0, 2}, glm::dvec3(8.0))}, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(t.diffuse, glm::dvec3(2.0));
}

// ---------------------------------------------------------------- Phong vs Blinn

TEST(ReferenceSpecular, PhongAndBlinnDifferAt45Degrees) {
  // N = V = (0,0,1), L = (1/sqrt2, 0, 1/sqrt2), n = 2.
  // Phong: R = 2N(N.L) - L = (0,0,sqrt2) - L = (-1/sqrt2, 0, 1/sqrt2); R.V = 1/sqrt2;
  //        (1/sqrt2)^2 = 0.5.
  // Blinn: H bisects N and L, so it is 22.5 deg from N: N.H = cos(22.5 deg);
  //        cos^2(22.5 deg) = (1 + cos 45 deg)/2 = (1 + 1/sqrt2)/2 = 0.853553...
  const glm::dvec3 L{kInvSqrt2, 0, kInvSqrt2};
  EXPECT_NEAR(phong_specular(kUp, L, kUp, 2.0), 0.5, kEps);
  EXPECT_NEAR(blinn_specular(kUp, L, kUp, 2.0), (1.0 + kInvSqrt2) / 2.0, kEps);
}

TEST(ReferenceSpecular, ShadeUsesTheMaterialModel) {
  // Same geometry as above, ks = 1, Il = 1: specular = 0.5 (Phong), 0.853553 (Blinn).
  const Light light = directional_towards({1, 0, 1});
  const Material phong = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 2.0, SpecularModel::Phong);
  const Material blinn = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 2.0, SpecularModel::Blinn);
  expect_near(shade(phong, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4}).specular, glm::dvec3(0.5));
  expect_near(shade(blinn, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4}).specular,
              glm::dvec3((1.0 + kInvSqrt2) / 2.0));
}

TEST(ReferenceSpecular, OverrideReplacesTheMaterialModel) {
  // A Blinn material rendered with --specular phong gives Phong's 0.5 (geometry above).
  const Light light = directional_towards({1, 0, 1});
  const Material blinn = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 2.0, SpecularModel::Blinn);
  expect_near(shade(blinn, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4}, SpecularModel::Phong).specular,
              glm::dvec3(0.5));
}

TEST(ReferenceSpecular, OverrideIgnoredForSpecularModelNone) {
  // LAMBERT (None) stays without highlight whatever --specular says; diffuse is
  // untouched: N.L = 1/sqrt2.
  const Light light = directional_towards({1, 0, 1});
  const Material lambert = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0), 2.0, SpecularModel::None);
  for (SpecularModel o : {SpecularModel::Phong, SpecularModel::Blinn, SpecularModel::None}) {
    const LightingTerms t = shade(lambert, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4}, o);
    expect_near(t.specular, glm::dvec3(0.0));
    expect_near(t.diffuse, glm::dvec3(kInvSqrt2));
  }
  EXPECT_EQ(effective_specular_model(lambert, SpecularModel::Blinn), SpecularModel::None);
}

TEST(ReferenceSpecular, BlinnIsZeroWhenLIsMinusV) {
  // L = (0,0,1), V = (0,0,-1): h = L + V = 0, so no half vector: 0, not NaN.
  EXPECT_EQ(blinn_specular(kUp, kUp, -kUp, 10.0), 0.0);
  EXPECT_EQ(blinn_specular(kUp, kUp, -kUp, 0.0), 0.0);
  // Through shade(): the eye below the shaded side, the light straight above it.
  // N.L = 1 > 0, so only the |h| guard stops the highlight; diffuse = 1.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0), 10.0, SpecularModel::Blinn);
  const LightingTerms t = shade(m, {directional_towards(kUp)}, glm::dvec3(0.0), point_up(), {0, 0, -3});
  EXPECT_TRUE(is_finite(t.total()));
  expect_near(t.specular, glm::dvec3(0.0));
  expect_near(t.diffuse, glm::dvec3(1.0));
}

TEST(ReferenceSpecular, PhongWhenLIsMinusVIsZero) {
  // L = N = (0,0,1), V = -N: R = N, R.V = -1 <= 0, so 0 (no pow of a negative base).
  EXPECT_EQ(phong_specular(kUp, kUp, -kUp, 3.5), 0.0);
}

// ---------------------------------------------------------------- specular_power extremes

TEST(ReferenceSpecularPower, ExponentZero) {
  // n = 0: c^0 = 1 for c > 0; 0 for c <= 0, including pow(0, 0) which is 0 here.
  EXPECT_EQ(specular_power(0.5, 0.0), 1.0);
  EXPECT_EQ(specular_power(1e-300, 0.0), 1.0);
  EXPECT_EQ(specular_power(0.0, 0.0), 0.0);
  EXPECT_EQ(specular_power(-0.5, 0.0), 0.0);
}

TEST(ReferenceSpecularPower, ContinuousInExponentAtZero) {
  // For c > 0, c^n -> 1 as n -> 0: c = 0.25, n = 1e-9: exp(1e-9 ln 0.25) = 1 - 1.386e-9.
  EXPECT_NEAR(specular_power(0.25, 1e-9), specular_power(0.25, 0.0), 2e-9);
}

TEST(ReferenceSpecularPower, HugeExponentIsAFiniteSpike) {
  // n = 1e6: 1^n = 1; (1 - 1e-6)^1e6 = exp(1e6 ln(1 - 1e-6)) = exp(-1 - 5e-7 - ...) ~ e^-1;
  // 0.5^1e6 underflows to 0; a negative base gives 0.
  EXPECT_EQ(specular_power(1.0, 1e6), 1.0);
  EXPECT_NEAR(specular_power(1.0 - 1e-6, 1e6), std::exp(-1.0), 1e-6);
  EXPECT_EQ(specular_power(0.5, 1e6), 0.0);
  EXPECT_EQ(specular_power(-0.999, 1e6), 0.0);
  EXPECT_EQ(specular_power(-0.999, 1e6 + 0.5), 0.0);  // non-integer n: pow would be NaN
}

TEST(ReferenceSpecularPower, ShadeFiniteForZeroAndHugeShininess) {
  // Geometry of PhongAndBlinnDifferAt45Degrees: n = 0 gives 1 (c > 0), n = 1e6
  // gives (1/sqrt2)^1e6 = 0 (Phong) and cos(22.5 deg)^1e6 = 0 (Blinn).
  const Light light = directional_towards({1, 0, 1});
  for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
    Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 0.0, model);
    expect_near(shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4}).specular, glm::dvec3(1.0));
    m.shininess = 1e6;
    const LightingTerms t = shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 4});
    EXPECT_TRUE(is_finite(t.total()));
    expect_near(t.specular, glm::dvec3(0.0));
  }
}

// ---------------------------------------------------------------- attenuation

TEST(ReferenceAttenuation, DirectionalIsOne) {
  const Light light = directional_towards(kUp);
  EXPECT_EQ(attenuation(light, 123.0), 1.0);
  EXPECT_EQ(attenuation(light, std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_EQ(sample_light(light, kOrigin, kUp).attenuation, 1.0);
}

TEST(ReferenceAttenuation, InverseSquare) {
  // 1/d^2: d = 2 -> 1/4, d = 0.5 -> 4.
  const Light light = point_at(kOrigin);
  EXPECT_NEAR(attenuation(light, 2.0), 0.25, kEps);
  EXPECT_NEAR(attenuation(light, 0.5), 4.0, kEps);
}

TEST(ReferenceAttenuation, Custom) {
  // [a0, a1, a2] = [1, 2, 3], d = 2: 1 + 2*2 + 3*4 = 17 -> 1/17.
  Light light = point_at(kOrigin);
  light.custom_attenuation = true;
  light.attenuation = {1, 2, 3};
  EXPECT_NEAR(attenuation(light, 2.0), 1.0 / 17.0, kEps);
  // Constant only ([0.5, 0, 0]): f = 2 at every distance, including 0.
  light.attenuation = {0.5, 0, 0};
  EXPECT_NEAR(attenuation(light, 0.0), 2.0, kEps);
  EXPECT_NEAR(attenuation(light, 1e6), 2.0, kEps);
}

TEST(ReferenceAttenuation, RangeWindowAtHalfRange) {
  // range = 4, d = 2: 1/d^2 = 1/4; (d/range)^4 = 1/16; window = (1 - 1/16)^2 = 225/256.
  Light light = point_at(kOrigin);
  light.range = 4.0;
  EXPECT_NEAR(attenuation(light, 2.0), 0.25 * 225.0 / 256.0, kEps);
}

TEST(ReferenceAttenuation, RangeWindowIsZeroAtAndBeyondRange) {
  // d = range: 1 - 1 = 0; d > range: 1 - (>1) < 0 clamps to 0.
  Light light = point_at(kOrigin);
  light.range = 4.0;
  EXPECT_EQ(attenuation(light, 4.0), 0.0);
  EXPECT_EQ(attenuation(light, 10.0), 0.0);
}

TEST(ReferenceAttenuation, RangeIgnoredByCustomAttenuation) {
  // KHR's window belongs to its 1/d^2 law: custom [1,2,3] at d = 2 stays 1/17 with range = 1.
  Light light = point_at(kOrigin);
  light.custom_attenuation = true;
  light.attenuation = {1, 2, 3};
  light.range = 1.0;
  EXPECT_NEAR(attenuation(light, 2.0), 1.0 / 17.0, kEps);
}

TEST(ReferenceAttenuation, ClampedAtZeroDistance) {
  // 1/d^2 at d = 0 would be Inf: the denominator clamps to 1e-12, f = 1e12.
  Light light = point_at(kOrigin);
  EXPECT_EQ(attenuation(light, 0.0), 1e12);
  // All-zero custom coefficients (rejected by the loader) clamp the same way.
  light.custom_attenuation = true;
  light.attenuation = {0, 0, 0};
  EXPECT_EQ(attenuation(light, 0.0), 1e12);
  EXPECT_EQ(attenuation(light, 5.0), 1e12);
}

TEST(ReferenceAttenuation, LightOnTheSurfaceIsFinite) {
  // Light at P: |Lpos - P| = 0 <= 1e-12, so L = N, d = 0, f = 1e12.
  const Light light = point_at(kOrigin, glm::dvec3(1.0));
  const LightSample s = sample_light(light, kOrigin, kUp);
  expect_near(s.L, kUp, 0.0);
  EXPECT_EQ(s.distance, 0.0);
  EXPECT_EQ(s.attenuation, 1e12);
  // shade(): kd = 1, N.L = 1 -> diffuse 1e12; Blinn with V = N: H = N, spec 1 -> 1e12.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.0), 8.0);
  const LightingTerms t = shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 2});
  EXPECT_TRUE(is_finite(t.total()));
  expect_near(t.diffuse, glm::dvec3(1e12), 1e-3);
  expect_near(t.specular, glm::dvec3(1e12), 1e-3);
}

TEST(ReferenceAttenuation, LightJustOffTheSurfaceKeepsItsDirection) {
  // |Lpos - P| = 1e-6 > 1e-12: L is the true direction (here (1,0,0), N.L = 0) and
  // f = 1/1e-12 = 1e12 (d^2 = 1e-12 equals the clamp).
  const LightSample s = sample_light(point_at({1e-6, 0, 0}), kOrigin, kUp);
  expect_near(s.L, {1, 0, 0});
  EXPECT_NEAR(s.attenuation, 1e12, 1e-3);
}

// ---------------------------------------------------------------- spot cone

TEST(ReferenceSpot, PointAndDirectionalAreOne) {
  EXPECT_EQ(spot_factor(point_at(kOrigin), {1, 0, 0}), 1.0);
  EXPECT_EQ(spot_factor(directional_towards(kUp), {1, 0, 0}), 1.0);
}

TEST(ReferenceSpot, SmoothInsideInnerConeIsOne) {
  // outer: cos = 0.5; inner: cos = 0.9. scale = 1/0.4, t = (cd - 0.5)/0.4.
  // cd = 1 (on axis): t = 1.25 -> 1; cd = 0.9 (inner edge): t = 1 -> 1.
  const Light light = spot_down(std::acos(0.9), std::acos(0.5));
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(1.0)), 1.0, kEps);
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(0.9)), 1.0, 1e-9);
}

TEST(ReferenceSpot, SmoothBetweenConesIsSquaredRamp) {
  // Same cones, cd = 0.7: t = (0.7 - 0.5)/0.4 = 0.5, factor = 0.25.
  const Light light = spot_down(std::acos(0.9), std::acos(0.5));
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(0.7)), 0.25, 1e-12);
}

TEST(ReferenceSpot, SmoothAtAndOutsideOuterConeIsZero) {
  // cd = cos_outer: t = 0 -> 0; cd = 0.4 < 0.5: t < 0 clamps to 0; behind the light too.
  const Light light = spot_down(std::acos(0.9), std::acos(0.5));
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(std::cos(light.outer_cone_angle))), 0.0, kEps);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(0.4)), 0.0);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(-1.0)), 0.0);
}

TEST(ReferenceSpot, SmoothEqualConesRampOverOneThousandth) {
  // inner = outer: the span is 0, so scale = 1/0.001 = 1000: a hard edge ramped over
  // 0.001 in cos. cd = cos_outer + 0.0005: t = 0.5, factor 0.25.
  const Light light = spot_down(std::acos(0.5), std::acos(0.5));
  const double cos_outer = std::cos(light.outer_cone_angle);
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(cos_outer + 0.0005)), 0.25, 1e-9);
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(cos_outer + 0.002)), 1.0, kEps);
}

TEST(ReferenceSpot, WarnInsideConeIsCosinePower) {
  // s = 2, outer cos = 0.5: cd = 0.8 -> 0.64; on axis cd = 1 -> 1.
  Light light = spot_down(0.0, std::acos(0.5));
  light.spot_exponent = 2.0;
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(0.8)), 0.64, kEps);
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(1.0)), 1.0, kEps);
}

TEST(ReferenceSpot, WarnAtAndOutsideOuterCone) {
  // At cd = cos_outer exactly (~0.5) the cone still includes the point: 0.5^2 = 0.25.
  // Just outside (cd = cos_outer - 1e-9): 0. Warn is discontinuous at the edge by design.
  Light light = spot_down(0.0, std::acos(0.5));
  light.spot_exponent = 2.0;
  const double cos_outer = std::cos(light.outer_cone_angle);
  EXPECT_NEAR(spot_factor(light, L_for_spot_cosine(cos_outer)), 0.25, 1e-12);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(cos_outer - 1e-9)), 0.0);
}

TEST(ReferenceSpot, WarnHugeExponentNegativeCosineIsZero) {
  // A cone wider than 90 deg (outer = 2 rad, cos = -0.416) lets cd = -0.3 pass the
  // cone test; s = 1e6 then meets a negative base, which specular_power sends to 0.
  // cd = -0.9 is outside the cone: 0. On axis: 1^1e6 = 1.
  Light light = spot_down(0.0, 2.0);
  light.spot_exponent = 1e6;
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(-0.3)), 0.0);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(-0.9)), 0.0);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(1.0)), 1.0);
  // With the default 45 deg cone a negative cd is simply outside: 0.
  light.outer_cone_angle = std::acos(kInvSqrt2);
  EXPECT_EQ(spot_factor(light, L_for_spot_cosine(-0.5)), 0.0);
}

TEST(ReferenceSpot, ShadeAppliesTheSpotAndAttenuation) {
  // Spot at (0,0,1) pointing down, smooth cones cos 0.9 / 0.5. Surface point
  // P = (1,0,0): Lpos - P = (-1,0,1), d = sqrt2, L = (-1/sqrt2, 0, 1/sqrt2);
  // cd = (0,0,-1).(1/sqrt2, 0, -1/sqrt2) = 1/sqrt2; t = (0.70711 - 0.5)/0.4 = 0.517767;
  // factor = t^2 = 0.268082; f = 1/d^2 = 0.5; N.L = 1/sqrt2.
  // diffuse = 0.5 * t^2 * 1/sqrt2 (kd = Il = 1).
  const Light light = spot_down(std::acos(0.9), std::acos(0.5));
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), 1.0);
  const SurfacePoint p{{1, 0, 0}, kUp, glm::dvec4(1.0)};
  const double t = (kInvSqrt2 - 0.5) / 0.4;
  const LightingTerms terms = shade(m, {light}, glm::dvec3(0.0), p, {1, 0, 5});
  expect_near(terms.diffuse, glm::dvec3(0.5 * t * t * kInvSqrt2), 1e-9);
}

// ---------------------------------------------------------------- grazing light

TEST(ReferenceGrazing, DiffuseIsContinuousThroughTheTerminator) {
  // L = (sqrt(1-e^2), 0, e): N.L = e. Diffuse = e for e > 0, 0 for e <= 0: -> 0 both sides.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.0), 1.0);
  for (double e : {1e-6, 1e-9, 0.0, -1e-9}) {
    const Light light = directional_towards({std::sqrt(1.0 - e * e), 0.0, e});
    const double diffuse = shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 5}).diffuse.x;
    EXPECT_NEAR(diffuse, std::max(e, 0.0), 1e-15) << "e = " << e;
  }
}

TEST(ReferenceGrazing, NoHighlightAtOrBelowTheTerminator) {
  // N.L = 0 exactly (L = (1,0,0)) and N.L < 0: specular 0 for both models, even
  // where the bare lobe is positive (Blinn with V = N: N.H = 1/sqrt2 at N.L = 0).
  for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
    const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 1.0, model);
    for (const glm::dvec3& L : {glm::dvec3(1, 0, 0), glm::dvec3(1, 0, -1e-9)}) {
      const LightingTerms t = shade(m, {directional_towards(L)}, glm::dvec3(0.0), point_up(), {0, 0, 5});
      expect_near(t.specular, glm::dvec3(0.0), 0.0);
    }
  }
  EXPECT_NEAR(blinn_specular(kUp, {1, 0, 0}, kUp, 1.0), kInvSqrt2, kEps);
}

TEST(ReferenceGrazing, PhongViewedAlongNormalIsContinuous) {
  // V = N, L = (sqrt(1-e^2), 0, e): R = 2N e - L = (-sqrt(1-e^2), 0, e), R.V = e.
  // n = 1: spec = e, times the terminator fade smoothstep(0, 0.01, e) below
  // N.L = 0.01; 0 at/below the terminator: no jump, like the diffuse term.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 1.0, SpecularModel::Phong);
  for (double e : {0.5, 0.02, 1e-3, 1e-6, 1e-9}) {
    const Light light = directional_towards({std::sqrt(1.0 - e * e), 0.0, e});
    const double t = std::min(e / kTerminatorWidth, 1.0), fade = t * t * (3 - 2 * t);
    EXPECT_NEAR(shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 5}).specular.x, e * fade, 1e-15) << "e = " << e;
  }
}

TEST(ReferenceGrazing, BlinnFadesContinuouslyToZeroAtTheTerminator) {
  // V = N, L = (sqrt(1-e^2), 0, e): N.H = sqrt((1+e)/2) -> 1/sqrt2 as e -> 0+.
  // The lecture's gate alone would drop the n = 1 highlight from 0.7071 to 0 at
  // N.L = 0; the fade smoothstep(0, 0.01, N.L) takes it there continuously.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(1.0), 1.0, SpecularModel::Blinn);
  auto spec_at = [&](double e) {
    return shade(m, {directional_towards({std::sqrt(1.0 - e * e), 0.0, e})}, glm::dvec3(0.0), point_up(), {0, 0, 5})
        .specular.x;
  };
  // Above the band: exactly the lecture's Blinn term.
  EXPECT_NEAR(spec_at(0.02), std::sqrt(1.02 / 2.0), 1e-12);
  EXPECT_NEAR(spec_at(0.01), std::sqrt(1.01 / 2.0), 1e-12);
  // Inside: the lobe times the fade; 0.005 is the middle of the band, fade 1/2.
  EXPECT_NEAR(spec_at(0.005), std::sqrt(1.005 / 2.0) * 0.5, 1e-12);
  // Continuous: consecutive samples 1e-4 apart in N.L never differ by more than
  // the fade's steepest slope (1.5/0.01 per unit N.L) allows, and it reaches 0.
  double previous = spec_at(0.02);
  for (double e = 0.02; e >= 0.0; e -= 1e-4) {
    const double s = spec_at(std::max(e, 0.0));
    EXPECT_LE(std::abs(s - previous), 150.0 * 1e-4 + 1e-12) << "e = " << e;
    previous = s;
  }
  EXPECT_NEAR(spec_at(1e-9), 0.0, 1e-12);
  EXPECT_EQ(spec_at(0.0), 0.0);
  EXPECT_EQ(terminator_fade(-1.0), 0.0);
  EXPECT_EQ(terminator_fade(kTerminatorWidth), 1.0);
}

// ---------------------------------------------------------------- materials, colours, lights

TEST(ReferenceMaterial, ConstantIsEmissionAndAmbientOnly) {
  // CONSTANT (lit = false): a light straight above (which would give diffuse 1 and
  // specular 1) contributes nothing; total = emission + Ia ka = 0.1 + 0.5*0.4 = 0.3.
  Material m = material_with(glm::dvec3(0.4), glm::dvec3(1.0), glm::dvec3(1.0), 10.0, SpecularModel::None);
  m.emission = glm::dvec3(0.1);
  m.lit = false;
  const LightingTerms t = shade(m, {directional_towards(kUp)}, glm::dvec3(0.5), point_up(), {0, 0, 5},
                                SpecularModel::Phong);
  expect_near(t.diffuse, glm::dvec3(0.0), 0.0);
  expect_near(t.specular, glm::dvec3(0.0), 0.0);
  expect_near(t.total(), glm::dvec3(0.3));
}

TEST(ReferenceMaterial, VertexColourMultipliesAmbientAndDiffuseOnly) {
  // color = (0.5, 0.25, 1, alpha 0.1); light, eye along N: N.L = 1, spec = 1.
  // ambient = Ia ka c = 1 * 0.4 * c = (0.2, 0.1, 0.4); diffuse = kd c = 0.8 c = (0.4, 0.2, 0.8);
  // specular = ks = 0.6 (not multiplied by c); alpha has no effect.
  const Material m = material_with(glm::dvec3(0.4), glm::dvec3(0.8), glm::dvec3(0.6), 5.0);
  const SurfacePoint p{kOrigin, kUp, {0.5, 0.25, 1.0, 0.1}};
  const LightingTerms t = shade(m, {directional_towards(kUp)}, glm::dvec3(1.0), p, {0, 0, 5});
  expect_near(t.ambient, {0.2, 0.1, 0.4});
  expect_near(t.diffuse, {0.4, 0.2, 0.8});
  expect_near(t.specular, glm::dvec3(0.6));
}

TEST(ReferenceMaterial, LightColourTintsDiffuseAndSpecular) {
  // Il = (1, 0.5, 0), L = V = N: diffuse = kd Il = Il; specular = ks Il = 0.5 Il.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(0.5), 5.0);
  const LightingTerms t = shade(m, {directional_towards(kUp, {1, 0.5, 0})}, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(t.diffuse, {1, 0.5, 0});
  expect_near(t.specular, {0.5, 0.25, 0});
}

TEST(ReferenceLights, SeveralLightsSum) {
  // Light 1: directional along N, Il = 1: diffuse 1, Blinn spec 1 (V = N).
  // Light 2: point at (0,0,2), Il = 4: L = N, f = 1/4 -> diffuse 1, spec 1.
  // Light 3: directional from below: nothing.
  // kd = 0.5, ks = 0.25: diffuse = 0.5 * (1 + 1) = 1; specular = 0.25 * 2 = 0.5.
  const Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.5), glm::dvec3(0.25), 20.0);
  const std::vector<Light> lights{directional_towards(kUp), point_at({0, 0, 2}, glm::dvec3(4.0)),
                                  directional_towards(-kUp, glm::dvec3(7.0))};
  const LightingTerms all = shade(m, lights, glm::dvec3(0.0), point_up(), {0, 0, 5});
  expect_near(all.diffuse, glm::dvec3(1.0));
  expect_near(all.specular, glm::dvec3(0.5));
  // And the sum equals the per-light shades added up.
  glm::dvec3 sum(0.0);
  for (const Light& l : lights) sum += shade(m, {l}, glm::dvec3(0.0), point_up(), {0, 0, 5}).total();
  expect_near(all.total(), sum);
}

TEST(ReferenceLights, TotalIsTheSumOfTheTerms) {
  Material m = material_with(glm::dvec3(0.1), glm::dvec3(0.2), glm::dvec3(0.3), 4.0);
  m.emission = glm::dvec3(0.05);
  const LightingTerms t = shade(m, {directional_towards({1, 0, 1})}, glm::dvec3(0.5), point_up(), {0, 1, 3});
  expect_near(t.total(), t.emission + t.ambient + t.diffuse + t.specular, 0.0);
}

// ---------------------------------------------------------------- robustness

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    const glm::dvec3 v(gauss(rng), gauss(rng), gauss(rng));
    const double length = glm::length(v);
    if (length > 1e-6) return v / length;
  }
}

// A light of random type and parameters, spanning the extremes: exponents 0 … 1e6,
// cones from 0 to past 90 deg (inner > outer too), custom coefficients including
// all zero, ranges, and lights exactly on the surface point.
Light random_light(std::mt19937_64& rng, const glm::dvec3& surface) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  const double extremes[] = {0.0, 1.0, 1e3, 1e6};
  Light light;
  light.type = static_cast<LightType>(std::uniform_int_distribution<int>(0, 2)(rng));
  light.intensity = glm::dvec3(unit(rng), unit(rng), unit(rng)) * 10.0;
  light.direction = random_unit(rng);
  light.position = pick(rng) == 0 ? surface : surface + random_unit(rng) * (unit(rng) * 20.0);
  light.custom_attenuation = pick(rng) == 0;
  light.attenuation = pick(rng) == 0 ? glm::dvec3(0.0) : glm::dvec3(unit(rng), unit(rng), unit(rng));
  light.range = pick(rng) == 0 ? 0.0 : unit(rng) * 30.0;
  light.inner_cone_angle = unit(rng) * 2.0;
  light.outer_cone_angle = unit(rng) * 2.0;
  if (pick(rng) < 2) light.spot_exponent = pick(rng) == 0 ? unit(rng) * 100.0 : extremes[pick(rng)];
  return light;
}

TEST(ReferenceRobustness, ThousandRandomInputsAreFinite) {
  std::mt19937_64 rng(20240531);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  const double exponents[] = {0.0, 1.0, 1e3, 1e6};
  for (int i = 0; i < 1000; ++i) {
    Material m = material_with(glm::dvec3(unit(rng)), glm::dvec3(unit(rng)), glm::dvec3(unit(rng)),
                               pick(rng) == 0 ? unit(rng) * 200.0 : exponents[pick(rng)],
                               static_cast<SpecularModel>(std::uniform_int_distribution<int>(0, 2)(rng)));
    m.emission = glm::dvec3(unit(rng));
    m.lit = pick(rng) != 0;
    SurfacePoint p{random_unit(rng) * (unit(rng) * 10.0), random_unit(rng),
                   glm::dvec4(unit(rng), unit(rng), unit(rng), unit(rng))};
    // The eye anywhere but on P; sometimes exactly opposite a directional light (L = -V).
    const glm::dvec3 eye = p.position + random_unit(rng) * (0.01 + unit(rng) * 50.0);
    std::vector<Light> lights;
    const int count = std::uniform_int_distribution<int>(0, 4)(rng);
    for (int k = 0; k < count; ++k) lights.push_back(random_light(rng, p.position));
    if (pick(rng) == 0) {
      Light facing = directional_towards(-glm::normalize(eye - p.position));
      lights.push_back(facing);
    }
    std::optional<SpecularModel> override_model;
    if (pick(rng) == 0) override_model = static_cast<SpecularModel>(std::uniform_int_distribution<int>(0, 2)(rng));

    const LightingTerms t = shade(m, lights, glm::dvec3(unit(rng)), p, eye, override_model);
    ASSERT_TRUE(is_finite(t.emission) && is_finite(t.ambient) && is_finite(t.diffuse) && is_finite(t.specular))
        << "input " << i;
    for (const Light& l : lights) {
      const LightSample s = sample_light(l, p.position, p.normal);
      ASSERT_TRUE(is_finite(s.L) && std::isfinite(s.attenuation) && std::isfinite(s.spot)) << "input " << i;
    }
  }
}

}  // namespace
}  // namespace vkphong::reference

// ---------------------------------------------------------------- the rest of the lecture's model
namespace vkphong::reference {
namespace {

TEST(ReferenceTransmission, HalfVectorIsTheLecturesForEtaAboveOne) {
  // L = N = +Z, V = -Z (the eye below the surface, light straight through):
  // lecture H' = (-L - eta V)/(eta - 1) = (-1 + eta)Z/(eta - 1) = +Z for every eta != 1.
  for (double eta : {1.5, 1.01, 2.0})
    expect_near(transmitted_half_vector({0, 0, 1}, {0, 0, -1}, eta), {0, 0, 1});
  // A slanted case: L = (0.6, 0, 0.8), V = (0, 0, -1), eta = 1.5:
  // -L - eta V = (-0.6, 0, 0.7); the lecture divides by 0.5, same direction.
  const glm::dvec3 h = transmitted_half_vector({0.6, 0, 0.8}, {0, 0, -1}, 1.5);
  expect_near(h, glm::dvec3(-0.6, 0, 0.7) / std::sqrt(0.36 + 0.49));
}

TEST(ReferenceTransmission, ContinuousThroughEtaOne) {
  // The lecture's formula divides by eta - 1; the normalised numerator does not
  // care: values at 1 - 1e-9, 1 and 1 + 1e-9 agree to 1e-8.
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.3, 0.1, 0.9)), V = glm::normalize(glm::dvec3(0.2, -0.4, -0.8));
  const glm::dvec3 at_one = transmitted_half_vector(L, V, 1.0);
  EXPECT_TRUE(is_finite(at_one));
  for (double eta : {1.0 - 1e-9, 1.0 + 1e-9}) expect_near(transmitted_half_vector(L, V, eta), at_one, 1e-8);
  // Straight through at eta = 1 (V = -L): the numerator vanishes; H' = L, finite.
  expect_near(transmitted_half_vector(L, -L, 1.0), L);
}

TEST(ReferenceTransmission, TermIsKtTimesPowerOfNDotHPrime) {
  // N = +Z, directional light from below-behind: L = (0.6, 0, -0.8) (N.L < 0, no
  // diffuse), eye above: V = +Z, eta = 1.5: h = -L - 1.5V = (-0.6, 0, -0.7):
  // N.H' = -0.7/sqrt(0.85) < 0 -> 0. With the eye below instead (V = -Z):
  // h = (-0.6, 0, 2.3), N.H' = 2.3/sqrt(0.36 + 5.29) = 0.967566; nt = 10, kt = 0.5.
  Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), 1.0, SpecularModel::None);
  m.transmission = glm::dvec3(0.5);
  m.transmission_exponent = 10.0;
  m.eta1 = 1.0;
  m.eta2 = 1.5;
  const Light light = directional_towards({0.6, 0, -0.8});
  EXPECT_EQ(shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, 5}).transmitted.x, 0.0);
  const double c = 2.3 / std::sqrt(0.36 + 5.29);
  const LightingTerms below = shade(m, {light}, glm::dvec3(0.0), point_up(), {0, 0, -5});
  EXPECT_NEAR(below.transmitted.x, 0.5 * std::pow(c, 10.0), kEps);
  EXPECT_NEAR(below.total().x, below.transmitted.x, kEps) << "transmitted light is part of the total";
}

TEST(ReferenceSchlick, WeightGoesFromKsHeadOnToOneAtGrazing) {
  // W = ks + (1 - ks)(1 - N.L)^5: ks at N.L = 1, 1 at N.L = 0, and at N.L = 0.5
  // ks = 0.2: 0.2 + 0.8/32 = 0.225.
  expect_near(schlick_weight(glm::dvec3(0.2), 1.0), glm::dvec3(0.2));
  expect_near(schlick_weight(glm::dvec3(0.2), 0.0), glm::dvec3(1.0));
  expect_near(schlick_weight(glm::dvec3(0.2), 0.5), glm::dvec3(0.225));
  // In shade(): light and eye at 60 degrees mirror-symmetric (R = V, spec = 1),
  // N.L = 0.5, so specular = W = 0.225 instead of ks = 0.2.
  Material m = material_with(glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.2), 10.0, SpecularModel::Phong);
  m.schlick_weight = true;
  const double s = std::sqrt(3.0) / 2.0;
  const Light light = directional_towards({s, 0, 0.5});
  expect_near(shade(m, {light}, glm::dvec3(0.0), point_up(), {-5 * s, 0, 5 * 0.5}).specular, glm::dvec3(0.225), 1e-12);
}

}  // namespace
}  // namespace vkphong::reference
