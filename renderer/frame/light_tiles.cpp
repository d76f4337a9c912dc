#include "frame/light_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/parallel.h"

namespace vkphong {
namespace {

// The shaders' smallest attenuation denominator (lighting.glsl kMinAttenuationDenominator).
constexpr double kTileMinDenominator = 1e-12;
// Slack for fp32: a cone's cosine is widened by this, a region by this share of
// the geometry's size (interpolated positions may stray by a few ulps).
constexpr double kConeCosineSlack = 1e-4;
constexpr double kRegionSlack = 1e-4;

double box_distance(const glm::dvec3& p, const LightBox& b) {
  const glm::dvec3 d = glm::max(glm::max(b.lo - p, p - b.hi), glm::dvec3(0.0));
  return glm::length(d);
}

double attenuation_bound(const gpu::Light& l, double d) {
  if (l.kind.y != 0u) {  // custom: non-increasing in d only with every coefficient >= 0
    const glm::dvec3 a(l.attenuation);
    if (a.x < 0.0 || a.y < 0.0 || a.z < 0.0) return std::numeric_limits<double>::infinity();
    return 1.0 / std::max(a.x + a.y * d + a.z * d * d, kTileMinDenominator);
  }
  double f = 1.0 / std::max(d * d, kTileMinDenominator);
  const double range = l.direction.w;
  if (range > 0.0) {
    const double r = d / range;
    const double window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
    f *= window * window;
  }
  return f;
}

// The largest cos(angle to the spot's axis) over the region's bounding sphere, widened.
double largest_cone_cosine(const gpu::Light& l, const LightBox& region) {
  const glm::dvec3 centre = 0.5 * (region.lo + region.hi), axis = glm::normalize(glm::dvec3(l.direction));
  const double radius = 0.5 * glm::length(region.hi - region.lo);
  const glm::dvec3 v = centre - glm::dvec3(l.position);
  const double dist = glm::length(v);
  if (dist <= radius) return 1.0;
  const double cos_t = std::clamp(glm::dot(axis, v) / dist, -1.0, 1.0), sin_t = std::sqrt(1.0 - cos_t * cos_t);
  const double sin_a = radius / dist, cos_a = std::sqrt(1.0 - sin_a * sin_a);
  if (cos_t >= cos_a) return 1.0;  // the axis passes through the sphere
  return std::min(1.0, cos_t * cos_a + sin_t * sin_a + kConeCosineSlack);  // cos(theta - alpha)
}

double spot_bound(const gpu::Light& l, const LightBox& region) {
  const double cd = largest_cone_cosine(l, region), cos_inner = l.cone.x, cos_outer = l.cone.y;
  if (l.kind.z != 0u) {  // Warn: cd^s inside the outer cone, non-decreasing in cd for s >= 0
    const double s = l.intensity.w;
    if (s < 0.0) return std::numeric_limits<double>::infinity();
    return cd >= cos_outer && cd > 0.0 ? std::pow(cd, s) : 0.0;
  }
  const double scale = 1.0 / std::max(0.001, cos_inner - cos_outer);
  const double t = std::clamp((cd - cos_outer) * scale, 0.0, 1.0);
  return t * t;
}

glm::dvec3 unproject(const glm::dmat4& inverse, double u, double v, double z) {
  const glm::dvec4 p = inverse * glm::dvec4(u, v, z, 1.0);
  return glm::dvec3(p) / p.w;
}

// The box of the frustum through the pixel rectangle [x0, x1] x [y0, y1]
// between view depths d0 and d1 (its 8 corners), met with the geometry's box.
LightBox tile_region(const LightTileInputs& in, const glm::dmat4& inverse, double d0, double d1, int x0, int y0,
                     int x1, int y1) {
  LightBox box{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
  const glm::dvec3 axis(in.view_axis);
  for (int corner = 0; corner < 4; ++corner) {
    const double u = 2.0 * (corner & 1 ? x1 : x0) / in.width - 1.0, v = 2.0 * (corner & 2 ? y1 : y0) / in.height - 1.0;
    const glm::dvec3 a = unproject(inverse, u, v, 0.25), b = unproject(inverse, u, v, 0.75);
    const double da = glm::dot(a, axis) + in.view_axis.w, rate = glm::dot(b - a, axis);
    if (!(std::abs(rate) > 1e-300) || !std::isfinite(rate)) return in.geometry;  // degenerate: the whole scene
    for (double d : {d0, d1}) {
      const glm::dvec3 p = a + (d - da) / rate * (b - a);
      box.lo = glm::min(box.lo, p);
      box.hi = glm::max(box.hi, p);
    }
  }
  const double slack = kRegionSlack * (1.0 + glm::length(in.geometry.hi - in.geometry.lo));
  return {glm::max(box.lo, in.geometry.lo) - slack, glm::min(box.hi, in.geometry.hi) + slack};
}

}  // namespace

double light_contribution_bound(const gpu::Light& light, const LightBox& region, const glm::dvec3& material) {
  if (region.empty()) return 0.0;
  const double d = box_distance(glm::dvec3(light.position), region);
  double bound = attenuation_bound(light, d);
  if (light.kind.x == uint32_t(LightType::Spot) && bound > 0.0) bound *= spot_bound(light, region);
  const glm::dvec3 weight = glm::dvec3(light.intensity) * material;
  const double channel = std::max({weight.x, weight.y, weight.z, 0.0});
  return bound > 0.0 && channel > 0.0 ? bound * channel : 0.0;
}

std::optional<glm::dvec3> material_bound(const std::vector<gpu::Material>& materials, const ShaderFeatures& features) {
  if (features.vertex_colors || features.uses(MapSlot::Params)) return std::nullopt;
  glm::dvec3 bound(0.0);
  for (const gpu::Material& m : materials) {
    if (m.flags.y != gpu::kShadeLit) continue;
    if (m.maps.z != gpu::kTexelFactors) return std::nullopt;  // the pbr models map a texel to kd and ks
    if (!(m.specular.w >= 0.0f) || !(m.transmission.w >= 0.0f)) return std::nullopt;
    // The shader's ks is max(ks - t, 0) + t x colour (scene.h's tint), at most max(ks, t) for a white colour.
    glm::dvec3 ks = glm::max(glm::dvec3(m.specular), glm::dvec3(m.refraction.y, m.refraction.z, m.refraction.w));
    if (m.flags.w != 0u) ks = glm::max(ks, glm::dvec3(1.0));  // Schlick: W = ks + (1 - ks)(1 - N.L)^5
    const glm::dvec3 sum = glm::max(glm::dvec3(m.diffuse), 0.0) + glm::max(ks, 0.0) +
                           glm::max(glm::dvec3(m.transmission), 0.0);
    if (!std::isfinite(sum.x + sum.y + sum.z)) return std::nullopt;
    bound = glm::max(bound, sum);
  }
  return bound;
}

HighlightBound highlight_bound(const std::vector<gpu::Material>& materials) {
  HighlightBound h;
  for (const gpu::Material& m : materials) {
    if (m.flags.y != gpu::kShadeLit || m.flags.x == gpu::kSpecularNone) continue;  // --specular keeps "none"
    glm::dvec3 ks = glm::max(glm::dvec3(m.specular), glm::dvec3(m.refraction.y, m.refraction.z, m.refraction.w));
    if (m.flags.w != 0u) ks = glm::max(ks, glm::dvec3(1.0));
    h.weight = glm::max(h.weight, glm::max(ks, 0.0));
    h.exponent = std::min(h.exponent, double(m.specular.w));
  }
  return h;
}

float highlight_skip_cosine(const gpu::Light& light, const LightBox& geometry, const HighlightBound& highlight,
                            double error) {
  const double slack = kRegionSlack * (1.0 + glm::length(geometry.hi - geometry.lo));
  const LightBox region{geometry.lo - slack, geometry.hi + slack};
  if (!(error > 0.0)) return 0.0f;  // no error allowed: skip only where c <= 0 (the term is exactly 0 there)
  const double bound = light_contribution_bound(light, region, highlight.weight);
  if (bound >= 0.0 && bound <= error) return 2.0f;  // within the share everywhere
  if (!std::isfinite(bound) || !(highlight.exponent > 0.0)) return 0.0f;  // (a NaN bound too)
  // bound x c^n <= bound x c^n_min <= error for 0 <= c <= c_min <= 1 and n >= n_min.
  const double c = std::pow(error / bound, 1.0 / highlight.exponent);
  if (!(c > 0.0)) return 0.0f;
  float f = float(std::min(c, 1.0));
  if (double(f) > c) f = std::nextafter(f, 0.0f);
  return f;
}

LightTileGrid cull_light_tiles(const LightTileInputs& in) {
  LightTileGrid g;
  g.columns = uint32_t((in.width + int(gpu::kLightTilePixels) - 1) / int(gpu::kLightTilePixels));
  g.rows = uint32_t((in.height + int(gpu::kLightTilePixels) - 1) / int(gpu::kLightTilePixels));
  g.point_words = (in.point + 31) / 32;
  g.spot_words = (in.spot + 31) / 32;
  const uint32_t words = g.words(), positional = in.point + in.spot;
  g.bits.assign(size_t(g.all_lights_list() + 1) * words, 0u);
  for (uint32_t i = 0; i < positional; ++i) {  // the list of every light
    const uint32_t word = i < in.point ? i / 32 : g.point_words + (i - in.point) / 32;
    g.bits[size_t(g.all_lights_list()) * words + word] |= 1u << ((i < in.point ? i : i - in.point) % 32);
  }
  double d0 = std::numeric_limits<double>::infinity(), d1 = -d0;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p(c & 1 ? in.geometry.hi.x : in.geometry.lo.x, c & 2 ? in.geometry.hi.y : in.geometry.lo.y,
                       c & 4 ? in.geometry.hi.z : in.geometry.lo.z);
    const double d = glm::dot(p, glm::dvec3(in.view_axis)) + in.view_axis.w;
    d0 = std::min(d0, d);
    d1 = std::max(d1, d);
  }
  d0 = std::max(d0, in.znear);
  const glm::dmat4 inverse = glm::inverse(in.view_proj);
  const double per_light = positional > 0 ? in.error / positional : 0.0;
  std::vector<uint64_t> kept(g.rows, 0);
  parallel_for(g.rows, [&](size_t y) {
    for (uint32_t x = 0; x < g.columns; ++x) {
      const int x0 = int(x * gpu::kLightTilePixels), y0 = int(y * gpu::kLightTilePixels);
      const int x1 = std::min(in.width, x0 + int(gpu::kLightTilePixels)), y1 = std::min(in.height, y0 + int(gpu::kLightTilePixels));
      const LightBox region = in.geometry.empty() || d1 < d0 ? LightBox{} : tile_region(in, inverse, d0, d1, x0, y0, x1, y1);
      uint32_t* tile = &g.bits[(size_t(y) * g.columns + x) * words];
      for (uint32_t i = 0; i < positional; ++i) {
        const gpu::Light& l = (*in.lights)[in.directional + i];
        if (light_contribution_bound(l, region, in.material) <= per_light) continue;  // dropped (a NaN is kept)
        const uint32_t word = i < in.point ? i / 32 : g.point_words + (i - in.point) / 32;
        tile[word] |= 1u << ((i < in.point ? i : i - in.point) % 32);
        ++kept[y];
      }
    }
  });
  for (uint64_t k : kept) g.kept += k;
  g.dropped = uint64_t(g.columns) * g.rows * positional - g.kept;
  return g;
}

LightBox geometry_box(const Scene& scene) {
  LightBox box{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
  const auto include = [&](const glm::dvec3& p) {
    box.lo = glm::min(box.lo, p);
    box.hi = glm::max(box.hi, p);
  };
  for (const Primitive& p : scene.primitives) {
    if (p.instances.empty())
      for (const glm::vec3& v : p.positions) include(glm::dvec3(v));
    for (size_t i = 0; i < p.instances.size(); ++i)
      for (const glm::dvec3& v : instance_box_corners(p, i)) include(v);
  }
  return box;
}

}  // namespace vkphong
