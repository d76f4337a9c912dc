// When the shaders may drop the fallback to the face normal
// (can_interpolate_to_zero, scene/normals.h), checked on closed-form cases,
// and the layout of the baked constants (shading/baked_constants.h).
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "scene/normals.h"
#include "shading/baked_constants.h"

namespace vkphong::test {
namespace {

TEST(NormalFallback, DistanceFromTheOriginToATriangle) {
  using glm::dvec3;
  // The face of the unit simplex: 1/sqrt(3), at its centre.
  EXPECT_NEAR(distance_to_origin({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1.0 / std::sqrt(3.0), 1e-15);
  // In the plane z = 2, around the z axis: 2.
  EXPECT_NEAR(distance_to_origin({-1, -1, 2}, {3, -1, 2}, {-1, 3, 2}), 2.0, 1e-15);
  // The origin on an edge: 0.
  EXPECT_NEAR(distance_to_origin({1, 0, 0}, {-1, 0, 0}, {0, 1, 0}), 0.0, 1e-15);
  // Nearest a corner (each corner in turn), and nearest an edge's inside.
  EXPECT_NEAR(distance_to_origin({2, 0, 0}, {3, 0, 0}, {2, 1, 0}), 2.0, 1e-15);
  EXPECT_NEAR(distance_to_origin({3, 0, 0}, {2, 0, 0}, {2, 1, 0}), 2.0, 1e-15);
  EXPECT_NEAR(distance_to_origin({3, 0, 0}, {2, 1, 0}, {2, 0, 0}), 2.0, 1e-15);
  EXPECT_NEAR(distance_to_origin({1, -1, 0}, {1, 1, 0}, {2, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(distance_to_origin({2, 0, 0}, {1, 1, 0}, {1, -1, 0}), 1.0, 1e-15);
}

Primitive triangle_with_normals(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  Primitive p;
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.normals = {a, b, c};
  p.indices = {0, 1, 2};
  return p;
}

TEST(NormalFallback, KeptOnlyWhereNormalsCanCancel) {
  const glm::vec3 z(0, 0, 1);
  EXPECT_FALSE(can_interpolate_to_zero(triangle_with_normals(z, z, z)));
  // Pairwise dot products below 0 (as on a crease of generated normals), yet
  // every mix stays far from 0: no fallback needed.
  const glm::vec3 a = glm::normalize(glm::vec3(1, 0, 0.5f)), b = glm::normalize(glm::vec3(-1, 0, 0.5f)),
                  c = glm::normalize(glm::vec3(0, 1, 0.5f));
  ASSERT_LT(glm::dot(a, b), 0.0f);
  EXPECT_FALSE(can_interpolate_to_zero(triangle_with_normals(a, b, c)));
  // Opposite normals: the midpoint of the edge is 0.
  EXPECT_TRUE(can_interpolate_to_zero(triangle_with_normals(z, -z, z)));
  // Around the origin in one plane: 0 inside the triangle.
  EXPECT_TRUE(can_interpolate_to_zero(
      triangle_with_normals({1, 0, 0}, glm::normalize(glm::vec3(-1, 1, 0)), glm::normalize(glm::vec3(-1, -1, 0)))));
  // Just below the margin, and just above it.
  const float e = float(kMinInterpolatedNormal);
  EXPECT_TRUE(can_interpolate_to_zero(triangle_with_normals({1, 0, 0.5f * e}, {-1, 0, 0.5f * e}, z)));
  EXPECT_FALSE(can_interpolate_to_zero(triangle_with_normals({1, 0, 2 * e}, {-1, 0, 2 * e}, {0, 1, 2 * e})));
  // Not finite, or no normals at all: kept.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(can_interpolate_to_zero(triangle_with_normals({nan, 0, 1}, z, z)));
  Primitive none = triangle_with_normals(z, z, z);
  none.normals.clear();
  EXPECT_TRUE(can_interpolate_to_zero(none));
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// Each field at the offset shaders/baked_constants.glsl reads it from, bit for bit.
TEST(BakedConstantsLayout, EveryFieldAtItsOffset) {
  gpu::FrameConstants frame{};
  frame.eye = {1.5f, -0.0f, 3.0f, 1.0f};
  frame.ambient = {0.25f, 0.5f, 0.75f, 0.0f};
  frame.options = {2u, 5u, 0u, 0u};
  gpu::Material m{};
  m.ambient = {0.1f, 0.2f, 0.3f, 0.5f};
  m.diffuse = {0.4f, 0.5f, 0.6f, 0.9f};
  m.specular = {0.7f, 0.8f, 0.9f, 80.0f};
  m.emission = {1.1f, 1.2f, 1.3f, 0.0f};
  m.transmission = {0.3f, 0.2f, 0.1f, 4.0f};
  m.refraction = {1.02f, 0.0f, 0.0f, 0.0f};
  m.flags = {1u, 1u, 0u, 1u};
  std::vector<gpu::Light> lights(6);
  for (size_t i = 0; i < lights.size(); ++i) {
    lights[i].position = {float(i), 2.0f, 3.0f, 1.0f};
    lights[i].cone = {0.9f, 0.8f - float(i) * 0.1f, 0.0f, 0.0f};
    lights[i].kind = {uint32_t(i % 3), 1u, 0u, 0u};
  }
  const std::vector<uint32_t> v = baked_values(frame, m, lights);
  ASSERT_EQ(v.size(), gpu::kBakedLightsOffset + gpu::kBakedLights * gpu::kBakedLightDwords);
  EXPECT_EQ(v[0], bits(1.5f));
  EXPECT_EQ(v[1], bits(-0.0f));  // the sign of zero too
  EXPECT_EQ(v[6], bits(0.75f));
  EXPECT_EQ(v[8], 2u);
  EXPECT_EQ(v[9], 5u);
  const uint32_t mo = gpu::kBakedMaterialOffset;
  EXPECT_EQ(v[mo + 3], bits(0.5f));         // ambient.w
  EXPECT_EQ(v[mo + 5], bits(0.5f));         // diffuse.y
  EXPECT_EQ(v[mo + 11], bits(80.0f));       // specular.w, the shininess
  EXPECT_EQ(v[mo + 14], bits(1.3f));        // emission.z
  EXPECT_EQ(v[mo + 19], bits(4.0f));        // transmission.w
  EXPECT_EQ(v[mo + 20], bits(1.02f));       // refraction.x
  EXPECT_EQ(v[mo + 27], 1u);                // flags.w
  for (uint32_t i = 0; i < gpu::kBakedLights; ++i) {
    const uint32_t lo = gpu::kBakedLightsOffset + i * gpu::kBakedLightDwords;
    EXPECT_EQ(v[lo], bits(float(i))) << i;                     // position.x
    EXPECT_EQ(v[lo + 17], bits(0.8f - float(i) * 0.1f)) << i;  // cone.y
    EXPECT_EQ(v[lo + 20], i % 3) << i;                         // kind.x
  }
  // Fewer lights than kBakedLights: the rest are zero.
  const std::vector<uint32_t> one = baked_values(frame, m, {lights[0]});
  EXPECT_EQ(one[gpu::kBakedLightsOffset + gpu::kBakedLightDwords], 0u);
}

}  // namespace
}  // namespace vkphong::test
