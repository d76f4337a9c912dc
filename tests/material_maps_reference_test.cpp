// The CPU reference of the material maps against closed forms (no device).
#include <cmath>

#include <gtest/gtest.h>

#include "reference/material_maps.h"

namespace vkphong::reference {
namespace {

Material metallic_roughness() {
  Material m;
  m.texel_model = TexelModel::MetallicRoughness;
  m.pbr_colour = {0.8, 0.6, 0.4};
  m.metallic = 1.0;
  m.roughness = 0.5;
  m.map(MapSlot::Params).texture = 0;
  return m;
}

// The derived mapping's lobe (docs/scene-format.md), written out.
double lobe_albedo(double r) {
  return 1.0 - r * r * r * (0.7308 - 5.7452 * r + 21.3175 * r * r - 24.5617 * r * r * r + 8.9528 * r * r * r * r);
}
double lobe_scale(double r, double n) { return (n + 2.0) / 8.0 * lobe_albedo(r) / (1.0 - std::pow(2.0, -(n + 2.0) / 2.0)); }

TEST(MaterialMapsReference, MetallicTexelOfOneHasNoDiffuseAndTheBaseColourAsF0) {
  MapTexels t;
  t.params = {0.0, 1.0, 1.0, 1.0};
  const Material m = apply_maps(metallic_roughness(), t);
  const double n = 2.0 / std::pow(0.5, 4.0) - 2.0;  // roughness 0.5 x 1: n = 30
  const double s = lobe_scale(0.5, n), e = lobe_albedo(0.5);
  EXPECT_EQ(m.diffuse, glm::dvec3(0.0));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(m.specular[c], glm::dvec3(0.8, 0.6, 0.4)[c] * s, 1e-12);
    EXPECT_NEAR(m.ambient[c], glm::dvec3(0.8, 0.6, 0.4)[c] * e, 1e-12);
    EXPECT_NEAR(m.specular_tinted[c], m.specular[c], 1e-12);
  }
  EXPECT_DOUBLE_EQ(m.shininess, n);
  t.params = {0.0, 0.5, 0.0, 1.0};  // dielectric, roughness 0.25
  const Material d = apply_maps(metallic_roughness(), t);
  const double nd = 2.0 / std::pow(0.25, 4.0) - 2.0;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(d.diffuse[c], 0.96 * glm::dvec3(0.8, 0.6, 0.4)[c], 1e-12);
    EXPECT_NEAR(d.specular[c], 0.04 * lobe_scale(0.25, nd), 1e-12);
    EXPECT_NEAR(d.ambient[c], d.diffuse[c] + 0.04 * lobe_albedo(0.25), 1e-12);
  }
  EXPECT_EQ(d.specular_tinted, glm::dvec3(0.0));
  EXPECT_DOUBLE_EQ(d.shininess, nd);
}

TEST(MaterialMapsReference, EmissiveAndOcclusionTexels) {
  Material m;
  m.emission = {2.0, 1.0, 0.5};
  m.ambient = {0.5, 0.5, 0.5};
  m.map(MapSlot::Emissive).texture = 0;
  m.map(MapSlot::Occlusion).texture = 1;
  MapTexels t;
  t.emissive = glm::dvec3(0.0);
  t.occlusion = 0.0;
  m.occlusion_strength = 1.0;
  EXPECT_EQ(apply_maps(m, t).emission, glm::dvec3(0.0));
  EXPECT_EQ(apply_maps(m, t).ambient, glm::dvec3(0.0));
  m.occlusion_strength = 0.25;
  EXPECT_EQ(apply_maps(m, t).ambient, glm::dvec3(0.375));  // 1 + 0.25 (0 - 1)
}

TEST(MaterialMapsReference, NormalMapFlatTexelIsNoMapAndATiltIsExact) {
  const glm::dvec3 N(0, 0, 1);
  const glm::dvec4 T(1, 0, 0, 1);
  EXPECT_EQ(apply_normal_map(N, T, {0.5, 0.5, 1.0}, 1.0), N);
  // Texel x = 1 (t.x = 1), z = 1: 45 degrees towards +T; scale 0.5 halves the tangent part.
  const glm::dvec3 tilted = apply_normal_map(N, T, {1.0, 0.5, 1.0}, 1.0);
  EXPECT_NEAR(tilted.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(tilted.z, std::sqrt(0.5), 1e-15);
  const glm::dvec3 half = apply_normal_map(N, T, {1.0, 0.5, 1.0}, 0.5);
  EXPECT_NEAR(half.x / half.z, 0.5, 1e-15);
  // y runs along B = cross(N, T) w: +Y for w = +1, -Y for w = -1.
  EXPECT_GT(apply_normal_map(N, T, {0.5, 1.0, 1.0}, 1.0).y, 0.7);
  EXPECT_LT(apply_normal_map(N, {1, 0, 0, -1}, {0.5, 1.0, 1.0}, 1.0).y, -0.7);
}

TEST(MaterialMapsReference, SpecularGlossinessMapsOntoKdKsAndN) {
  Material m;
  m.texel_model = TexelModel::SpecularGlossiness;
  m.pbr_colour = {0.5, 0.5, 0.5};
  m.pbr_specular = {1.0, 1.0, 1.0};
  m.glossiness = 1.0;
  m.map(MapSlot::Base).texture = 0;
  m.map(MapSlot::Params).texture = 1;
  MapTexels t;
  t.base = {0.2, 0.4, 0.6, 1.0};
  t.params = {0.1, 0.2, 0.9, 0.5};  // glossiness 0.5: roughness 0.5, n = 30
  const Material r = apply_maps(m, t);
  // F0 = (0.1, 0.2, 0.9): kd = diffuse (1 - 0.9), ks = F0 scale, ka = kd + F0 E; nothing of ks tinted.
  const double sc = lobe_scale(0.5, 30.0), e = lobe_albedo(0.5);
  const glm::dvec3 kd = glm::dvec3(0.1, 0.2, 0.3) * 0.1, f0(0.1, 0.2, 0.9);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(r.diffuse[c], kd[c], 1e-12);
    EXPECT_NEAR(r.specular[c], f0[c] * sc, 1e-12);
    EXPECT_NEAR(r.ambient[c], kd[c] + f0[c] * e, 1e-12);  // no longer max(kd, ks)
    EXPECT_NEAR(r.ambient_untinted()[c], f0[c] * e, 1e-12);
  }
  EXPECT_EQ(r.specular_tinted, glm::dvec3(0.0));
  EXPECT_DOUBLE_EQ(r.shininess, 30.0);
}

}  // namespace
}  // namespace vkphong::reference
