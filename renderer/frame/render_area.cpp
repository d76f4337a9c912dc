#include "frame/render_area.h"

#include <algorithm>
#include <cmath>

namespace vkphong {

VkRect2D drawn_bounds(const Scene& scene, const glm::mat4& view_proj, int width, int height) {
  const VkRect2D whole{{0, 0}, {uint32_t(width), uint32_t(height)}};
  // Clip w below this counts as "at the eye": a projection of such a vertex is
  // not a bound of the clipped triangle.
  constexpr double kMinW = 1e-6;
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  const auto include = [&](const glm::dvec3& v) {
    const glm::dvec4 c = glm::dmat4(view_proj) * glm::dvec4(v, 1.0);
    if (!(c.w > kMinW) || !std::isfinite(c.x) || !std::isfinite(c.y)) return false;
    // With every w > 0 the clipped triangle projects inside the hull of its
    // projected vertices, so their bounds bound what is rasterised.
    const double x = (c.x / c.w * 0.5 + 0.5) * width, y = (c.y / c.w * 0.5 + 0.5) * height;
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
    return true;
  };
  for (const Primitive& p : scene.primitives) {
    if (p.instances.empty())
      for (uint32_t i : p.indices)
        if (!include(glm::dvec3(p.positions[i]))) return whole;
    // Instanced: each instance's box holds its vertices, its projected corners their projections.
    for (size_t i = 0; i < p.instances.size(); ++i)
      for (const glm::dvec3& v : instance_box_corners(p, i))
        if (!include(v)) return whole;
  }
  const auto clamp = [](double v, int n) { return int(std::clamp(v, 0.0, double(n))); };
  const int x0 = clamp(std::floor(lo_x) - 1.0, width), x1 = clamp(std::ceil(hi_x) + 1.0, width);
  const int y0 = clamp(std::floor(lo_y) - 1.0, height), y1 = clamp(std::ceil(hi_y) + 1.0, height);
  if (x1 <= x0 || y1 <= y0) return {{0, 0}, {1, 1}};
  return {{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

}  // namespace vkphong
