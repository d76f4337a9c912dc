// The per-tile light culling's bound (frame/light_tiles.h) against the fp64
// reference: for every light type and attenuation law, one light's
// contribution (diffuse + specular + transmitted, any channel) at points of a
// box, with any normal and eye, never exceeds light_contribution_bound() for
// that box; and cull_light_tiles() drops a light from a tile only where that
// bound is within error / lights.
#include <algorithm>
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "frame/gpu_scene.h"
#include "frame/light_tiles.h"
#include "reference/lighting.h"

namespace vkphong {
namespace {

glm::dvec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  glm::dvec3 v(n(rng), n(rng), n(rng));
  return glm::normalize(v);
}

// Every kind of positional light the shaders attenuate: 1/d^2, with a range,
// custom 1/(a0 + a1 d + a2 d^2), smooth and Warn spots (one with a custom law).
std::vector<Light> tile_test_lights(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), cone(0.05, 1.2);
  std::vector<Light> lights;
  for (int i = 0; i < 60; ++i) {
    Light l;
    l.position = {u(rng), u(rng), u(rng)};
    l.intensity = glm::dvec3(0.5, 1.0, 2.0) * (0.2 + std::abs(u(rng)));
    switch (i % 6) {
      case 0: break;
      case 1: l.range = 0.5 + std::abs(u(rng)); break;
      case 2: l.custom_attenuation = true; l.attenuation = {0.3, 0.5 * std::abs(u(rng)), 0.2}; break;
      case 3: l.type = LightType::Spot; break;
      case 4: l.type = LightType::Spot; l.spot_exponent = 6.0; break;
      default:
        l.type = LightType::Spot;
        l.spot_exponent = 0.5;
        l.custom_attenuation = true;
        l.attenuation = {1.0, 0.0, 0.5};
    }
    if (l.type == LightType::Spot) {
      l.direction = random_unit(rng);
      l.outer_cone_angle = cone(rng);
      l.inner_cone_angle = 0.5 * l.outer_cone_angle;
    }
    lights.push_back(l);
  }
  return lights;
}

std::vector<Material> tile_test_materials() {
  Material phong;
  phong.diffuse = {0.7, 0.5, 0.3};
  phong.specular = {0.5, 0.5, 0.5};
  phong.shininess = 40.0;
  phong.specular_model = SpecularModel::Phong;
  Material glass = phong;  // Schlick's weight, Blinn, transmission
  glass.specular_model = SpecularModel::Blinn;
  glass.schlick_weight = true;
  glass.shininess = 3.0;
  glass.transmission = {0.4, 0.4, 0.6};
  glass.transmission_exponent = 2.0;
  glass.eta2 = 1.3;
  return {phong, glass};
}

TEST(LightTiles, BoundHoldsAgainstTheReference) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0), c(-2.0, 2.0);
  const std::vector<Material> materials = tile_test_materials();
  std::vector<gpu::Material> gpu_materials;
  for (const Material& m : materials) gpu_materials.push_back(gpu_material(m));
  const std::optional<glm::dvec3> weight = material_bound(gpu_materials, ShaderFeatures{});
  ASSERT_TRUE(weight.has_value());
  int zero = 0, finite = 0, tight = 0;
  for (const Light& light : tile_test_lights(rng)) {
    for (int b = 0; b < 20; ++b) {
      const glm::dvec3 centre(c(rng), c(rng), c(rng)), half(0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng));
      const LightBox box{centre - half, centre + half};
      const double bound = light_contribution_bound(gpu_light(light), box, *weight);
      ASSERT_FALSE(std::isnan(bound));
      zero += bound == 0.0;
      finite += std::isfinite(bound);
      double largest = 0.0;
      for (int p = 0; p < 200; ++p) {
        reference::SurfacePoint point;
        point.position = box.lo + glm::dvec3(u(rng), u(rng), u(rng)) * (box.hi - box.lo);
        point.normal = random_unit(rng);
        const glm::dvec3 eye = point.position + (0.5 + 3.0 * u(rng)) * random_unit(rng);
        for (const Material& m : materials) {
          const reference::LightingTerms t = reference::shade(m, {light}, glm::dvec3(0.0), point, eye);
          const glm::dvec3 sum = t.diffuse + t.specular + t.transmitted;
          const double contribution = std::max({sum.x, sum.y, sum.z});
          largest = std::max(largest, contribution);
          ASSERT_LE(contribution, bound * (1.0 + 1e-9)) << light.name << " type " << int(light.type) << " bound " << bound;
        }
      }
      tight += bound > 0.0 && largest > 0.05 * bound;
    }
  }
  // The cases the test must reach: lights out of range or cone (bound 0), and
  // bounds that are not vacuous.
  EXPECT_GT(zero, 50);
  EXPECT_GT(finite, 1000);
  EXPECT_GT(tight, 100);
}

// The highlight's skip cosine (tiled_lights.glsl skips a light's highlight
// where every lane's R.V or N.H is at most it): against the fp64 reference, at
// points of a box with any normal and eye, one light's highlight wherever its
// cosine is at most the skip cosine is within the error, for Phong (n = 40)
// and Blinn with Schlick's weight (n = 3, W = max(ks, 1)); and attained, within
// float rounding, by a point light lit head-on at the box's nearest point and
// seen at exactly the skip cosine, so a cosine too large or too small fails.
TEST(LightTiles, HighlightSkipCosineBoundsTheSkippedHighlight) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0), c(-2.0, 2.0);
  const std::vector<Material> materials = tile_test_materials();
  std::vector<gpu::Material> gpu_materials;
  for (const Material& m : materials) gpu_materials.push_back(gpu_material(m));
  const HighlightBound all = highlight_bound(gpu_materials), phong_only = highlight_bound({gpu_materials[0]});
  EXPECT_EQ(all.exponent, 3.0);
  EXPECT_EQ(all.weight, glm::dvec3(1.0));  // Schlick's max(ks, 1)
  const double error = 1e-3;
  int skipped = 0, attained = 0;
  for (const Light& light : tile_test_lights(rng)) {
    for (int b = 0; b < 10; ++b) {
      const glm::dvec3 centre(c(rng), c(rng), c(rng)), half(0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng));
      const LightBox box{centre - half, centre + half};
      const double skip = highlight_skip_cosine(gpu_light(light), box, all, error);
      ASSERT_TRUE(skip >= 0.0 && skip <= 2.0) << skip;
      for (int p = 0; p < 200; ++p) {
        reference::SurfacePoint point;
        point.position = box.lo + glm::dvec3(u(rng), u(rng), u(rng)) * (box.hi - box.lo);
        point.normal = random_unit(rng);
        const glm::dvec3 eye = point.position + (0.5 + 3.0 * u(rng)) * random_unit(rng);
        const glm::dvec3 L = glm::normalize(light.position - point.position), V = glm::normalize(eye - point.position);
        for (const Material& m : materials) {
          const double cosine = m.specular_model == SpecularModel::Phong
                                    ? glm::dot(2.0 * glm::dot(point.normal, L) * point.normal - L, V)
                                    : glm::dot(point.normal, glm::normalize(L + V));
          if (cosine > skip) continue;
          const glm::dvec3 h = reference::shade(m, {light}, glm::dvec3(0.0), point, eye).specular;
          ASSERT_LE(std::max({h.x, h.y, h.z}), error * (1.0 + 1e-6)) << light.name << " cosine " << cosine;
          skipped += cosine > 0.0;
        }
      }
      // Attained: a point light with Phong's highlight (no Schlick), at the nearest point, N = L = R.
      const double tight = highlight_skip_cosine(gpu_light(light), box, phong_only, error);
      const glm::dvec3 nearest = glm::clamp(light.position, box.lo, box.hi);
      if (light.type != LightType::Point || tight <= 0.0 || tight >= 1.0 || glm::distance(nearest, light.position) < 1e-3)
        continue;
      reference::SurfacePoint point;
      point.position = nearest;
      point.normal = glm::normalize(light.position - nearest);
      const glm::dvec3 side = glm::normalize(glm::cross(point.normal, random_unit(rng)));
      const glm::dvec3 V = tight * point.normal + std::sqrt(1.0 - tight * tight) * side;
      const glm::dvec3 h = reference::shade(materials[0], {light}, glm::dvec3(0.0), point, nearest + V).specular;
      // Above by at most 1e-3: the GPU light's fp32 fields against the reference's doubles (as
      // above); below by at most 1e-2: the region's fp32 slack (1e-4 of the box's size) brings
      // the light nearer by that, the bound up by twice that over d.
      const double ratio = std::max({h.x, h.y, h.z}) / error;
      EXPECT_LE(ratio, 1.0 + 1e-3) << light.name;
      EXPECT_GE(ratio, 0.99) << light.name;
      ++attained;
    }
  }
  EXPECT_GT(skipped, 1000);
  EXPECT_GT(attained, 20);
  // No error allowed, or an exponent of 0: only cosines <= 0 (where the highlight is exactly 0).
  const gpu::Light near = gpu_light(tile_test_lights(rng)[0]);
  const LightBox unit{glm::dvec3(-1.0), glm::dvec3(1.0)};
  EXPECT_EQ(highlight_skip_cosine(near, unit, all, 0.0), 0.0f);
  HighlightBound flat = all;
  flat.exponent = 0.0;
  EXPECT_EQ(highlight_skip_cosine(near, unit, flat, error), 0.0f);
  // A light whose range misses the box: its highlight is 0 there, always skipped.
  Light ranged;
  ranged.position = {10.0, 0.0, 0.0};
  ranged.range = 1.0;
  EXPECT_EQ(highlight_skip_cosine(gpu_light(ranged), unit, all, error), 2.0f);
}

// The bound is attained: for a point light and a material without Schlick's
// weight or transmission, at the box's point nearest the light, lit head-on
// (N = L) and seen along the reflection (V = R = N), one light's terms are
// f(d_min) I (kd + ks), the bound itself. So a bound too large fails here, one
// too small fails above and here.
TEST(LightTiles, BoundIsAttainedAtTheNearestPoint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0), c(-2.0, 2.0);
  const Material phong = tile_test_materials()[0];
  const std::optional<glm::dvec3> weight = material_bound({gpu_material(phong)}, ShaderFeatures{});
  ASSERT_TRUE(weight.has_value());
  int checked = 0;
  for (const Light& light : tile_test_lights(rng)) {
    if (light.type != LightType::Point) continue;
    for (int b = 0; b < 20; ++b) {
      const glm::dvec3 centre(c(rng), c(rng), c(rng)), half(0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng), 0.05 + 0.5 * u(rng));
      const LightBox box{centre - half, centre + half};
      const glm::dvec3 nearest = glm::clamp(light.position, box.lo, box.hi);
      if (glm::distance(nearest, light.position) < 1e-3) continue;  // the light inside the box: bound 1e12
      const double bound = light_contribution_bound(gpu_light(light), box, *weight);
      if (bound < 1e-9) continue;  // out of range
      reference::SurfacePoint point;
      point.position = nearest;
      point.normal = glm::normalize(light.position - nearest);
      const reference::LightingTerms t =
          reference::shade(phong, {light}, glm::dvec3(0.0), point, nearest + 2.0 * point.normal);
      const glm::dvec3 sum = t.diffuse + t.specular + t.transmitted;
      // 1e-3: the GPU light's fp32 position, intensity and range against the reference's doubles
      // (the range window amplifies them near its edge); a factor of 2 either way fails.
      EXPECT_NEAR(std::max({sum.x, sum.y, sum.z}) / bound, 1.0, 1e-3) << light.name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(LightTiles, MaterialsWithoutABoundAreRefused) {
  Material m = tile_test_materials()[0];
  m.shininess = -1.0;
  EXPECT_FALSE(material_bound({gpu_material(m)}, ShaderFeatures{}).has_value());
  ShaderFeatures colours;
  colours.vertex_colors = true;
  EXPECT_FALSE(material_bound({gpu_material(tile_test_materials()[0])}, colours).has_value());
  Light negative;
  negative.custom_attenuation = true;
  negative.attenuation = {1.0, -0.5, 0.1};
  EXPECT_TRUE(std::isinf(light_contribution_bound(gpu_light(negative), {glm::dvec3(5.0), glm::dvec3(6.0)}, glm::dvec3(1.0))));
}

// 64 point lights with a range of 0.6 over a 4 x 4 plane seen from z = 5: a
// tile keeps a light exactly where its bound exceeds error / 64, the list of
// every light keeps all, and most (tile, light) pairs are dropped.
TEST(LightTiles, TilesDropOnlyBoundedLights) {
  std::vector<gpu::Light> lights;
  for (int i = 0; i < 64; ++i) {
    Light l;
    l.position = {-1.8 + 0.5 * (i % 8), -1.8 + 0.5 * (i / 8), 0.2};
    l.range = 0.6;
    lights.push_back(gpu_light(l));
  }
  LightTileInputs in;
  in.lights = &lights;
  in.point = 64;
  const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 5), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
  in.view_proj = glm::perspective(0.9, 1.0, 0.1, 100.0) * view;
  in.view_axis = glm::dvec4(0, 0, -1, 5.0);
  in.znear = 0.1;
  in.geometry = {glm::dvec3(-2, -2, 0), glm::dvec3(2, 2, 0)};
  in.width = in.height = 128;
  in.error = 1e-3;
  const LightTileGrid g = cull_light_tiles(in);
  ASSERT_EQ(g.columns, 8u);
  ASSERT_EQ(g.rows, 8u);
  ASSERT_EQ(g.words(), 2u);
  EXPECT_EQ(g.bits[g.all_lights_list() * 2], ~0u);
  EXPECT_EQ(g.bits[g.all_lights_list() * 2 + 1], ~0u);
  EXPECT_EQ(g.kept + g.dropped, 64u * 64u);
  EXPECT_GT(g.dropped, g.kept * 4) << "a light of range 0.6 reaches few of the 8 x 8 tiles";
  EXPECT_GT(g.kept, 64u) << "each light reaches at least its own tile";
}

}  // namespace
}  // namespace vkphong
