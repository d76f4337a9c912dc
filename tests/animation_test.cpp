// Animation sampling against closed forms (glTF 2.0 Appendix C): STEP holds
// the left key, LINEAR is the affine midpoint, rotations slerp along the
// shorter arc (half the angle halfway), CUBICSPLINE is the Hermite value with
// tangents scaled by the key interval; clamping outside the keys; malformed
// samplers are named, never sampled.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/animation.h"

namespace vkphong {
namespace {

AnimationSampler make(Interpolation i, std::vector<double> times, std::vector<double> values, size_t width) {
  AnimationSampler s;
  s.interpolation = i;
  s.times = std::move(times);
  s.values = std::move(values);
  s.width = width;
  return s;
}

// Double arithmetic on a few terms: results agree with the closed form to a few ulps.
constexpr double kTol = 1e-12;

TEST(AnimationSampling, StepHoldsTheLeftKeyUpToTheNext) {
  const AnimationSampler s = make(Interpolation::Step, {0.0, 1.0, 2.0}, {0, 0, 0, 5, 5, 5, 9, 9, 9}, 3);
  EXPECT_EQ(sample(s, 0.0, false)[0], 0.0);
  EXPECT_EQ(sample(s, 0.999, false)[0], 0.0);
  EXPECT_EQ(sample(s, 1.0, false)[0], 5.0);
  EXPECT_EQ(sample(s, 1.999, false)[1], 5.0);
  EXPECT_EQ(sample(s, 2.0, false)[2], 9.0);
}

TEST(AnimationSampling, LinearIsTheAffineInterpolation) {
  const AnimationSampler s = make(Interpolation::Linear, {1.0, 3.0}, {0, -2, 4, 10, 2, 8}, 3);
  const std::vector<double> mid = sample(s, 2.0, false);
  EXPECT_NEAR(mid[0], 5.0, kTol);
  EXPECT_NEAR(mid[1], 0.0, kTol);
  EXPECT_NEAR(mid[2], 6.0, kTol);
  EXPECT_NEAR(sample(s, 1.5, false)[0], 2.5, kTol);
}

TEST(AnimationSampling, ClampsBeforeTheFirstAndAfterTheLastKey) {
  const AnimationSampler s = make(Interpolation::Linear, {1.0, 3.0}, {7, 7, 7, 10, 10, 10}, 3);
  EXPECT_EQ(sample(s, -5.0, false)[0], 7.0);
  EXPECT_EQ(sample(s, 0.0, false)[0], 7.0);
  EXPECT_EQ(sample(s, 3.0, false)[0], 10.0);
  EXPECT_EQ(sample(s, 1e9, false)[0], 10.0);
  EXPECT_EQ(sample(s, NAN, false)[0], 7.0);  // never a NaN pose
}

TEST(AnimationSampling, SlerpHalfwayIsHalfTheAngle) {
  // Identity to 90 degrees about Z (x, y, z, w): halfway is 45 degrees.
  const double h = std::sqrt(0.5);
  const AnimationSampler s = make(Interpolation::Linear, {0.0, 2.0}, {0, 0, 0, 1, 0, 0, h, h}, 4);
  const std::vector<double> q = sample(s, 1.0, true);
  const double half = 3.14159265358979323846 / 8;  // 45 degrees: the quaternion holds half of it
  EXPECT_NEAR(q[2], std::sin(half), kTol);
  EXPECT_NEAR(q[3], std::cos(half), kTol);
  EXPECT_NEAR(q[0], 0.0, kTol);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, kTol);
  // A quarter of the way: 22.5 degrees (slerp is uniform in angle, nlerp is not).
  const std::vector<double> quarter = sample(s, 0.5, true);
  EXPECT_NEAR(quarter[2], std::sin(half / 2), kTol);
}

TEST(AnimationSampling, SlerpTakesTheShorterArc) {
  // 0 and 350 degrees about Z, the second key given as the negated quaternion
  // (the long way round): halfway is -5 degrees, not 175.
  const double a = 350.0 * 3.14159265358979323846 / 180.0 / 2;
  const AnimationSampler s = make(Interpolation::Linear, {0.0, 1.0}, {0, 0, 0, 1, 0, 0, -std::sin(a), -std::cos(a)}, 4);
  const std::vector<double> q = sample(s, 0.5, true);
  const double angle = 2.0 * std::atan2(q[2], q[3]);  // signed, about +Z
  EXPECT_NEAR(angle, -5.0 * 3.14159265358979323846 / 180.0, 1e-9);
}

TEST(AnimationSampling, RotationKeysAreNormalised) {
  const AnimationSampler s = make(Interpolation::Step, {0.0}, {0, 0, 0, 2}, 4);
  EXPECT_NEAR(sample(s, 0.0, true)[3], 1.0, kTol);
}

TEST(AnimationSampling, CubicSplineIsTheHermiteValue) {
  // Keys at 1 and 3 (dt = 2): v0 = 1, out-tangent b0 = 4; v1 = 5, in-tangent a1 = -2.
  // Layout per key: in-tangent, value, out-tangent.
  const AnimationSampler s = make(Interpolation::CubicSpline, {1.0, 3.0}, {0, 1, 4, -2, 5, 0}, 1);
  for (double t : {1.0, 1.5, 2.0, 2.7, 3.0}) {
    const double u = (t - 1.0) / 2.0, dt = 2.0;
    const double expected = (2 * u * u * u - 3 * u * u + 1) * 1.0 + (u * u * u - 2 * u * u + u) * dt * 4.0 +
                            (-2 * u * u * u + 3 * u * u) * 5.0 + (u * u * u - u * u) * dt * -2.0;
    EXPECT_NEAR(sample(s, t, false)[0], expected, kTol) << "t = " << t;
  }
  // The closed form at u = 1/2: (v0 + v1) / 2 + dt (b0 - a1) / 8 = 3 + 2 * 6 / 8.
  EXPECT_NEAR(sample(s, 2.0, false)[0], 4.5, kTol);
}

TEST(AnimationSampling, WeightsOfSeveralTargetsInterpolateEach) {
  const AnimationSampler s = make(Interpolation::Linear, {0.0, 1.0}, {0, 1, 1, 0}, 2);
  const std::vector<double> w = sample(s, 0.25, false);
  EXPECT_NEAR(w[0], 0.25, kTol);
  EXPECT_NEAR(w[1], 0.75, kTol);
}

TEST(AnimationSampling, MalformedSamplersAreNamed) {
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {0.0, 0.0}, {0, 0, 0, 1, 1, 1}, 3)), "");  // not increasing
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {1.0, 0.5}, {0, 0, 0, 1, 1, 1}, 3)), "");
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {0.0, NAN}, {0, 0, 0, 1, 1, 1}, 3)), "");
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {0.0, 1.0}, {0, 0, 0}, 3)), "");       // too few values
  EXPECT_NE(sampler_problem(make(Interpolation::CubicSpline, {0.0, 1.0}, {0, 0, 0, 1, 1, 1}, 3)), "");  // no tangents
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {0.0, 1.0}, {0, 0, 0, 1, INFINITY, 1}, 3)), "");
  EXPECT_NE(sampler_problem(make(Interpolation::Linear, {}, {}, 3)), "");
  EXPECT_EQ(sampler_problem(make(Interpolation::Linear, {0.0, 1.0}, {0, 0, 0, 1, 1, 1}, 3)), "");
}

}  // namespace
}  // namespace vkphong
