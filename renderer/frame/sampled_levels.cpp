#include "frame/sampled_levels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame/gpu_scene.h"

namespace vkphong {
namespace {

constexpr double kNoFragments = std::numeric_limits<double>::infinity();

// Every vertex outside the same clip plane (Vulkan's 0 <= z <= w): the triangle draws nothing.
bool outside_one_clip_plane(const glm::dvec4 c[3]) {
  auto all = [&](auto outside) { return outside(c[0]) && outside(c[1]) && outside(c[2]); };
  return all([](const glm::dvec4& v) { return v.x < -v.w; }) || all([](const glm::dvec4& v) { return v.x > v.w; }) ||
         all([](const glm::dvec4& v) { return v.y < -v.w; }) || all([](const glm::dvec4& v) { return v.y > v.w; }) ||
         all([](const glm::dvec4& v) { return v.z < 0.0; }) || all([](const glm::dvec4& v) { return v.z > v.w; });
}

// The largest texels-per-world-unit stretch of the triangle is at least each edge's.
double triangle_edge_stretch(const glm::dvec3 world[3], const glm::dvec2 texels[3]) {
  double most = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double length = glm::length(world[(k + 1) % 3] - world[k]);
    if (length > 0.0) most = std::max(most, glm::length(texels[(k + 1) % 3] - texels[k]) / length);
  }
  return most;
}

struct SampledTextureUse {
  bool bounded = true;      // every draw that reads it samples it with its fragments' own derivatives
  double lod = kNoFragments;  // the least lod bound over its triangles, for a texture of 1x1 texel
};

// The least lod bound of one (primitive, map) pair over its triangles and
// instances; `size`: the texture's, which scales the texcoords to texels per axis as the sampler does.
double least_lod_of_map(const Primitive& p, const TextureRef& ref, const glm::dmat4& view_proj, int width, int height,
                 double stretch, glm::dvec2 size) {
  const std::vector<glm::vec2>& uv = p.texcoords[ref.texcoord == 1 ? 1 : 0];
  if (uv.size() < p.positions.size()) return -kNoFragments;  // (0, 0) everywhere: the base level, magnified
  const glm::dmat2 transform(glm::dmat3(ref.uv_transform));
  double least = kNoFragments;
  for (size_t i = 0; i < p.instance_count(); ++i) {
    const glm::dmat4 placement = p.instance(i);
    for (size_t t = 0; t < p.triangle_count(); ++t) {
      glm::dvec3 world[3];
      glm::dvec4 clip[3];
      glm::dvec2 texels[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = p.indices[3 * t + size_t(k)];
        world[k] = glm::dvec3(placement * glm::dvec4(glm::dvec3(p.positions[v]), 1.0));
        clip[k] = view_proj * glm::dvec4(world[k], 1.0);
        texels[k] = size * (transform * glm::dvec2(uv[v]));
      }
      least = std::min(least, lod_lower_bound(world, clip, texels, width, height, stretch));
      if (least == -kNoFragments) return least;
    }
  }
  return least;
}

}  // namespace

double projection_stretch(const glm::dmat4& view_proj, int width, int height) {
  // Rows of the 3x3 part (glm is column-major: m[column][row]).
  auto row = [&](int r) { return glm::dvec3(view_proj[0][r], view_proj[1][r], view_proj[2][r]); };
  const glm::dvec3 rx = row(0), ry = row(1), rw = row(3);
  // d pixel_x = W/2 / w (rx - ndc_x rw) . d; the largest over |ndc| <= a is at an end, a
  // covering a 2-pixel reach outside the image.
  auto most = [&](const glm::dvec3& r, double a) { return std::max(glm::length(r - a * rw), glm::length(r + a * rw)); };
  const double ax = 1.0 + 4.0 / width, ay = 1.0 + 4.0 / height;
  const double sx = 0.5 * width * most(rx, ax), sy = 0.5 * height * most(ry, ay);
  return std::sqrt(sx * sx + sy * sy);
}

double lod_lower_bound(const glm::dvec3 world[3], const glm::dvec4 clip[3], const glm::dvec2 texels[3], int width,
                       int height, double stretch) {
  if (outside_one_clip_plane(clip)) return kNoFragments;
  double inv_w[3];
  glm::dvec2 s[3];  // pixels
  for (int k = 0; k < 3; ++k) {
    if (!(clip[k].w > 0.0)) return -kNoFragments;
    inv_w[k] = 1.0 / clip[k].w;
    s[k] = {(clip[k].x * inv_w[k] + 1.0) * 0.5 * width, (clip[k].y * inv_w[k] + 1.0) * 0.5 * height};
  }
  const glm::dvec2 e1 = s[1] - s[0], e2 = s[2] - s[0];
  const double twice_screen = e1.x * e2.y - e1.y * e2.x;
  if (twice_screen == 0.0) return kNoFragments;
  if (!std::isfinite(twice_screen)) return -kNoFragments;
  // 1/w is affine in screen space: its gradient, and its largest value at a
  // pixel up to 2 pixels (along x and y) outside the triangle.
  const double d1 = inv_w[1] - inv_w[0], d2 = inv_w[2] - inv_w[0];
  const double gx = (d1 * e2.y - d2 * e1.y) / twice_screen, gy = (d2 * e1.x - d1 * e2.x) / twice_screen;
  const double reach = 2.0 * (std::abs(gx) + std::abs(gy));
  // A triangle seen nearly edge-on (1/w changing by more than a tenth of itself
  // across 2 pixels) would have its quads' extrapolated pixels anywhere along its
  // plane's line through the eye: its reach is capped at that tenth (the header's
  // one exception to the bound).
  const double least_inv_w = std::min({inv_w[0], inv_w[1], inv_w[2]});
  if (!std::isfinite(reach)) return -kNoFragments;
  const double most_inv_w = std::max({inv_w[0], inv_w[1], inv_w[2]}) + std::min(reach, 0.1 * least_inv_w);
  const glm::dvec2 f1 = texels[1] - texels[0], f2 = texels[2] - texels[0];
  const double twice_texels = std::abs(f1.x * f2.y - f1.y * f2.x);
  const double det = twice_texels / std::abs(twice_screen) * (inv_w[0] * inv_w[1] * inv_w[2]) /
                     (most_inv_w * most_inv_w * most_inv_w);
  const double by_area = 0.5 * std::log2(det) - 0.5;
  const double by_stretch = std::log2(triangle_edge_stretch(world, texels) / (most_inv_w * stretch)) - 1.0;
  const double lod = std::max(by_area, by_stretch);
  return std::isnan(lod) ? -kNoFragments : lod;
}

std::vector<uint32_t> finest_sampled_levels(const Scene& scene, std::optional<ShadingModel> override_model,
                                            const glm::dmat4& view_proj, int width, int height) {
  const double stretch = projection_stretch(view_proj, width, height);
  std::vector<SampledTextureUse> uses(scene.textures.size());
  for (const Primitive& p : scene.primitives) {
    if (p.indices.empty()) continue;  // not drawn
    const Material& m = scene.materials[p.material];
    const bool phong = shading_of(scene, p, override_model) == ShadingModel::Phong && p.topology == Topology::Triangles;
    for (const TextureRef& ref : m.maps) {
      if (!ref.present() || size_t(ref.texture) >= uses.size()) continue;
      SampledTextureUse& use = uses[size_t(ref.texture)];
      if (!phong) use.bounded = false;
      const Texture& tex = scene.textures[size_t(ref.texture)];
      if (use.bounded)
        use.lod = std::min(use.lod, least_lod_of_map(p, ref, view_proj, width, height, stretch,
                                              glm::dvec2(double(tex.width), double(tex.height))));
    }
  }
  std::vector<uint32_t> finest(uses.size(), 0);
  for (size_t t = 0; t < uses.size(); ++t) {
    const double lod = uses[t].lod - 0.5;  // the header's margin
    if (uses[t].bounded && lod >= 1.0) finest[t] = uint32_t(std::min(std::floor(lod), 31.0));
  }
  return finest;
}

uint32_t droppable_levels(int width, int height, uint32_t levels, uint32_t finest) {
  uint32_t drop = std::min(finest, levels > 0 ? levels - 1 : 0);
  auto exact = [&](uint32_t j) { return ((width >> j) << j) == width && ((height >> j) << j) == height; };
  while (drop > 0 && !exact(drop)) --drop;
  return drop;
}

}  // namespace vkphong
