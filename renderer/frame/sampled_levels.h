// The finest mip level a frame can sample of each texture, so that the levels
// finer than that are neither uploaded nor kept (frame/gpu_textures.h). The
// bound is conservative: a texture loses level j only when every fragment that
// may read it computes a level of detail above j + 1/2, so the image is the
// one the full chain gives (the kept chain's level 0 is the full chain's level
// j, its size exactly 2^-j of the base's, so the sampler's level of detail
// drops by exactly j): bit for bit with *_MIPMAP_NEAREST, within a float ulp
// with *_MIPMAP_LINEAR, whose blend fraction lavapipe rounds from the shifted
// level of detail (tests/sampled_levels_render_test.cpp; docs/performance.md,
// "Textured models").
//
// Per triangle, two lower bounds of the sampler's rho (texels per pixel,
// the longer screen derivative of the texel coordinates, per component or
// Euclidean; lod = log2(rho)), the larger taken:
// - area: the perspective-correct mapping's Jacobian J (texels per pixel)
//   has |det J| = A_t / A_s * w^3 / (w0 w1 w2) at a point of clip depth w
//   (A_t, A_s: the triangle's texel and screen areas), smallest where 1/w is
//   largest, and rho >= sqrt(|det J| / 2);
// - stretch: J = T P^-1 with T the triangle's texels per world unit (its
//   largest stretch at least that of each edge) and P the world-to-pixel
//   Jacobian of the projection, whose stretch is at most C / w (C from the
//   view-projection matrix's rows and the viewport, over the screen), so
//   rho >= |T e| / |e| * w / C / 2 for each edge e (this one holds also when
//   the texel triangle has no area).
// Quad pixels up to 2 pixels outside the triangle are counted in 1/w's
// bound, that reach capped at a tenth of 1/w: a triangle seen nearly edge-on
// extrapolates its quads' pixels anywhere along its plane, which no bound
// covers (the one place the bound is not strict); a further 1/2 level covers
// the derivatives being differences over a pixel and the driver's log2.
// On real files the least over all triangles is what counts, and a few
// triangles whose texcoords nearly coincide (magnified texels) keep the base
// level: DamagedHelmet, WaterBottle and CesiumMilkTruck at 512x512 drop none
// (docs/performance.md, "Textured models").
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// A frame's world-to-pixel stretch constant C (above) for a view-projection
// matrix and a width x height viewport.
double projection_stretch(const glm::dmat4& view_proj, int width, int height);

// A lower bound of the level of detail (log2 rho, before the 1/2 margin) of
// every fragment, and the quad pixels beside it, of the triangle with
// world-space vertices `world`, clip-space `clip` and texel coordinates
// `texels`. +infinity: it draws nothing (outside one clip plane, or no screen
// area); -infinity: no useful bound (a vertex at or behind the eye).
double lod_lower_bound(const glm::dvec3 world[3], const glm::dvec4 clip[3], const glm::dvec2 texels[3], int width,
                       int height, double stretch);

// Per scene texture, the finest level (0 = the base) any draw of the frame can
// sample, before the texture's size is considered: 0 for a texture a non-Phong
// draw reads, a large value for one no draw reads.
std::vector<uint32_t> finest_sampled_levels(const Scene& scene, std::optional<ShadingModel> override_model,
                                            const glm::dmat4& view_proj, int width, int height);

// How many of the finest levels of a width x height texture with `levels` mip
// levels may be dropped when `finest` is the finest level sampled: at most
// levels - 1, and only while both sizes are multiples of 2^j (so the kept base
// is exactly 2^-j of the full one and the level of detail shifts exactly).
uint32_t droppable_levels(int width, int height, uint32_t levels, uint32_t finest);

}  // namespace vkphong
