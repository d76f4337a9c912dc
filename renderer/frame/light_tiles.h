// Per-screen-tile light culling for Phong's fragment stage past the baked
// light count (shaders/tiled_lights.glsl reads the result; docs/lighting.md,
// "Many lights", states the bound). The image is cut into kLightTilePixels
// squares; a tile keeps a point or spot light unless an upper bound of that
// light's contribution anywhere the tile can see is at most
// error / (point + spot lights), so on every pixel and channel the lights a
// tile drops add up to at most `error` (absolute, linear output units).
// Directional lights reach every point alike and are never dropped.
//
// The bound, per light, over the tile's region (its frustum between the
// nearest and farthest view depth of the scene's geometry, as a box, met with
// the geometry's box): the attenuation at the region's nearest distance (1/d^2
// and the range window, or 1/(a0 + a1 d + a2 d^2) with every a >= 0, all
// non-increasing in d), the spot factor at the cone's largest cosine over the
// region's bounding sphere (0 outside the outer cone), times max over channels
// of I x (kd + W + kt) with W = ks, or max(ks, 1) with Schlick's weight: every
// other factor of one light's terms (N.L, the highlight's and transmission's
// powers of cosines, the terminator fade) is at most 1.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shaders/gpu_types.h"
#include "shading/pipeline_variant.h"

namespace vkphong {

// The default error bound: 2^-12, below the smallest step of an 8-bit sRGB
// encoding of a [0, 1] value (1 / (255 x 12.92) = 3.0e-4, at black), so the
// dropped lights cannot move an 8-bit PNG pixel by more than that one step.
inline constexpr double kDefaultLightCullError = 1.0 / 4096.0;

struct LightBox {
  glm::dvec3 lo{0.0}, hi{-1.0};  // empty when any hi < lo
  bool empty() const { return hi.x < lo.x || hi.y < lo.y || hi.z < lo.z; }
};

// The upper bound of one light's contribution (diffuse + specular +
// transmitted, any channel) at any point of `region`, for materials whose
// per-channel kd + W + kt is at most `material` (see above). +infinity where no
// bound is known (custom attenuation with a negative coefficient, a Warn
// exponent below 0); 0 where the light cannot reach the region (outside its
// range or its cone).
double light_contribution_bound(const gpu::Light& light, const LightBox& region, const glm::dvec3& material);

// The per-channel kd + W + kt bound over the lit materials, or nullopt where
// some material's terms have none (a negative shininess or transmission
// exponent), or where per-vertex colours or per-texel parameter maps could
// scale kd or ks past the material's factors, or a pbr texel model maps texels to them.
std::optional<glm::dvec3> material_bound(const std::vector<gpu::Material>& materials, const ShaderFeatures& features);

// What bounds the highlight's term over the lit materials that have one: its
// weight per channel (ks, or max(ks, 1) with Schlick's) and the smallest
// exponent n. No such material: weight 0, exponent +infinity.
struct HighlightBound {
  glm::dvec3 weight{0.0};
  double exponent = std::numeric_limits<double>::infinity();
};
HighlightBound highlight_bound(const std::vector<gpu::Material>& materials);

// The cosine (R.V or N.H) at or below which one light's highlight is at most
// `error` at every point of `geometry` (its weight bound there times
// cosine^exponent, every other factor at most 1), rounded down to a float; 0
// where no positive cosine is that small (no bound, or an exponent of 0), and
// 2 (above every cosine) where the highlight's bound alone is within `error`.
float highlight_skip_cosine(const gpu::Light& light, const LightBox& geometry, const HighlightBound& highlight,
                            double error);

struct LightTileGrid {
  uint32_t columns = 0, rows = 0;
  uint32_t point_words = 0, spot_words = 0;  // per tile: one bit per light
  // (columns x rows + 1) x words(): tile (x, y) at y x columns + x; the last
  // list keeps every light (a subgroup whose lanes span tiles walks it).
  std::vector<uint32_t> bits;
  uint32_t words() const { return point_words + spot_words; }
  uint32_t all_lights_list() const { return columns * rows; }
  uint64_t kept = 0, dropped = 0;  // (tile, light) pairs over the tiles
};

struct LightTileInputs {
  const std::vector<gpu::Light>* lights;  // the light buffer: directional, point, spot (kLightTypes order)
  uint32_t directional = 0, point = 0, spot = 0;
  glm::dmat4 view_proj{1.0};
  glm::dvec4 view_axis{0.0};  // xyz: the viewing direction, w: -dot(eye, xyz) (FrameConstants::view_axis)
  double znear = 0.0;         // perspective: nothing nearer is drawn; orthographic: 0
  LightBox geometry;          // the drawn vertices' world box
  int width = 0, height = 0;
  glm::dvec3 material{1.0};  // material_bound()
  double error = kDefaultLightCullError;
};

LightTileGrid cull_light_tiles(const LightTileInputs& in);

// The world box of every drawn vertex (instances through their boxes).
LightBox geometry_box(const Scene& scene);

}  // namespace vkphong
