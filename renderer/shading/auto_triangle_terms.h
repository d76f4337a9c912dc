// The angle phi that --shading auto's error model reads (auto_shading.h), per
// triangle, from what the lights and the material make vary across it. The
// interpolating models (flat, Gouraud, fast-phong) err where the lighting
// changes within a triangle; it changes with the normal's turn, and:
// - the highlight, only where one can be seen: it moves with the normal's,
//   the view's and the light's turn, but where every light's highlight varies
//   by less than kInvisibleHighlightSpread over the whole triangle (a bound,
//   as hybrid's per-triangle test: docs/shading-hybrid.md), those turns
//   change nothing any model could show;
// - the diffuse, with each point light's direction and attenuation across
//   the face (flat takes one value a face, so a large face near a point light
//   errs even where its normal does not turn).
// How the terms enter the fitted model, and what is derived rather than
// fitted: docs/bench.md, "--shading auto".
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// 2^-12 of linear radiance, hybrid's threshold (docs/shading-hybrid.md): below
// one step of an 8-bit sRGB preview near black.
inline constexpr double kInvisibleHighlightSpread = 1.0 / 4096.0;

// A cone of directions about a unit axis; half_angle >= pi/2: no bound.
struct DirectionCone {
  glm::dvec3 axis{0, 0, 1};
  double half_angle = 0;
};

// The cone about the normalised sum of a, b, c (any length) that holds their directions.
DirectionCone cone_of_directions(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Bounds, over every point of a triangle, on one highlight factor max(c, 0)^n
// (c = R.V for Phong, N.H for Blinn) times the terminator's fade
// smoothstep(0, 0.01, N.L), with N, L, V in their cones: [low, high]; both 0
// where N.L <= 0 everywhere (no highlight is drawn there).
struct HighlightRange {
  double low = 0, high = 1;
};
HighlightRange highlight_range(const DirectionCone& N, const DirectionCone& L, const DirectionCone& V,
                               SpecularModel model, double n);

// What a material, the lights and the eye make of one triangle.
struct TriangleTerms {
  double normal_turn = 0;   // the largest angle between its vertex normals
  double view_turn = 0;     // ... between the directions from its vertices to the eye
  bool highlight_seen = false;     // some light's highlight varies by more than the threshold on it
  double highlight_light_turn = 0; // the largest light turn among those lights
  double diffuse_turn = 0;  // the lights' direction turn plus attenuation's relative spread, weighted by their diffuse
  // phi: the larger of the normal's turn and the diffuse turn; where a
  // highlight is seen, at least the normal's turn plus half the view's, and
  // half the view's and its light's turn (R turns by the view's and the
  // light's turn as by twice the normal's).
  double phi() const;
};

// What the render adds to the scene's own lighting, and how it builds its pipelines.
struct AutoLighting {
  bool environment = false;                // lit by an environment map too (its reflection can put a highlight anywhere)
  std::optional<SpecularModel> specular;   // --specular: overrides every lit material's model
};

// `eye` homogeneous (camera.h homogeneous_eye).
TriangleTerms triangle_terms(const Material& m, const std::vector<Light>& lights, const glm::dvec4& eye,
                             const AutoLighting& lighting, const glm::dvec3 P[3], const glm::dvec3 N[3]);

}  // namespace vkphong
