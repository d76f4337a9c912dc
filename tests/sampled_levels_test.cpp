// The level-of-detail bound behind dropping unsampled mip levels
// (frame/sampled_levels.h), against the level of detail measured by finite
// differences (one-pixel steps, as dFdx/dFdy take) of the perspective-correct
// texel coordinates at a lattice of points of each triangle, with rho the
// larger per-component derivative (the smaller of the two ways a sampler may
// measure it): the bound must never exceed what a fragment sees (that would
// drop a level a pixel samples), and it must be within 2 levels of it (not
// vacuous), also on a triangle whose texels are a line (no area).
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "frame/sampled_levels.h"

namespace vkphong {
namespace {

constexpr int kWidth = 640, kHeight = 480;

// The perspective-correct texel coordinate at screen point s of the triangle.
glm::dvec2 texel_at(const glm::dvec4 clip[3], const glm::dvec2 texels[3], glm::dvec2 s) {
  glm::dvec2 p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = {(clip[k].x / clip[k].w + 1.0) * 0.5 * kWidth, (clip[k].y / clip[k].w + 1.0) * 0.5 * kHeight};
  auto cross = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
  const double area = cross(p[1] - p[0], p[2] - p[0]);
  const double l1 = cross(s - p[0], p[2] - p[0]) / area, l2 = cross(p[1] - p[0], s - p[0]) / area;
  const double l[3] = {1.0 - l1 - l2, l1, l2};
  double sum = 0.0;
  glm::dvec2 t(0.0);
  for (int k = 0; k < 3; ++k) {
    sum += l[k] / clip[k].w;
    t += l[k] / clip[k].w * texels[k];
  }
  return t / sum;
}

// The least measured level of detail over a lattice of points of the triangle.
double least_measured_lod(const glm::dvec4 clip[3], const glm::dvec2 texels[3]) {
  glm::dvec2 p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = {(clip[k].x / clip[k].w + 1.0) * 0.5 * kWidth, (clip[k].y / clip[k].w + 1.0) * 0.5 * kHeight};
  double least = std::numeric_limits<double>::infinity();
  constexpr int n = 24;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const glm::dvec2 s = p[0] + (p[1] - p[0]) * (double(i) / n) + (p[2] - p[0]) * (double(j) / n);
      const glm::dvec2 t = texel_at(clip, texels, s);
      const glm::dvec2 dx = glm::abs(texel_at(clip, texels, s + glm::dvec2(1, 0)) - t);
      const glm::dvec2 dy = glm::abs(texel_at(clip, texels, s + glm::dvec2(0, 1)) - t);
      least = std::min(least, std::log2(std::max({dx.x, dx.y, dy.x, dy.y})));
    }
  return least;
}

TEST(SampledLevels, LodBoundNeverExceedsTheMeasuredLod) {
  // A perspective camera at the origin looking down -Z (w = view depth), and
  // triangles from head-on to steeply tilted, near and far.
  const glm::dmat4 view_proj = glm::dmat4(1.0 / 0.8, 0, 0, 0, 0, -1.0 / 0.6, 0, 0, 0, 0, 0, -1, 0, 0, 0.1, 0);
  const double stretch = projection_stretch(view_proj, kWidth, kHeight);
  const glm::dvec2 uv_sets[2][3] = {{{0, 0}, {2048, 0}, {0, 2048}}, {{0, 0}, {1500, 300}, {750, 150}}};  // 2nd: a line
  for (const auto& texels : uv_sets)
    for (double depth : {2.0, 5.0, 40.0})
      for (double tilt : {0.0, 0.3, 0.7, 0.95}) {
        const glm::dvec3 world[3] = {{-0.5 * depth, -0.4 * depth, -depth * (1.0 - tilt * 0.5)},
                                     {0.6 * depth, -0.3 * depth, -depth},
                                     {-0.1 * depth, 0.5 * depth, -depth * (1.0 + tilt * 0.5)}};
        glm::dvec4 clip[3];
        for (int k = 0; k < 3; ++k) clip[k] = view_proj * glm::dvec4(world[k], 1.0);
        const double bound = lod_lower_bound(world, clip, texels, kWidth, kHeight, stretch);
        const double measured = least_measured_lod(clip, texels);
        EXPECT_GT(bound, -1e9) << "depth " << depth << " tilt " << tilt;
        EXPECT_LE(bound, measured) << "depth " << depth << " tilt " << tilt;
        // Not vacuous: the area bound gives away ~0.7 levels here, the stretch bound (the
        // line of texels) ~1.6 (its factor 2 between per-component and Euclidean rho, and
        // the projection's stretch taken over the whole screen).
        EXPECT_GT(bound, measured - 2.0) << "depth " << depth << " tilt " << tilt;
      }
}

TEST(SampledLevels, NoBoundWhereAVertexIsBehindTheEyeOrTheTexelsAreOnePoint) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const glm::dvec3 world[3] = {{0, 0, -1}, {1, 0, -1}, {0, 1, -1}};
  const glm::dvec2 texels[3] = {{0, 0}, {64, 0}, {0, 64}};
  const glm::dvec4 behind[3] = {{0, 0, 0.5, 1}, {1, 0, 0.5, 1}, {0, 1, -0.5, -0.5}};
  EXPECT_EQ(lod_lower_bound(world, behind, texels, kWidth, kHeight, 100.0), -kInf);
  const glm::dvec4 left[3] = {{-3, 0, 0.5, 1}, {-2, 0, 0.5, 1}, {-2, 1, 0.5, 1}};  // x < -w at every vertex
  EXPECT_EQ(lod_lower_bound(world, left, texels, kWidth, kHeight, 100.0), kInf);
  const glm::dvec2 point[3] = {{3, 3}, {3, 3}, {3, 3}};  // one texel coordinate: magnified, the base level
  const glm::dvec4 front[3] = {{0, 0, 0.5, 1}, {0.5, 0, 0.5, 1}, {0, 0.5, 0.5, 1}};
  EXPECT_EQ(lod_lower_bound(world, front, point, kWidth, kHeight, 100.0), -kInf);
}

TEST(SampledLevels, DroppedLevelsKeepTheSizesExactHalvings) {
  EXPECT_EQ(droppable_levels(2048, 2048, 12, 3), 3u);
  EXPECT_EQ(droppable_levels(2048, 1024, 12, 31), 10u);  // 1024 = 2^10: level 11 of 1024 is not a halving
  EXPECT_EQ(droppable_levels(1000, 1000, 10, 5), 3u);    // 1000 = 8 x 125
  EXPECT_EQ(droppable_levels(999, 999, 10, 5), 0u);
  EXPECT_EQ(droppable_levels(512, 512, 1, 4), 0u);       // no mip chain: the base only
}

}  // namespace
}  // namespace vkphong
