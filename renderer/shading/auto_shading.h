// --shading auto --error-budget E: per draw (glTF primitive), the cheapest of
// the six shading models whose predicted error keeps the frame's mean FLIP
// against per-fragment Phong in fp64 within E. Predicted from what the scene
// says (each draw's projected triangle size, the angle its normals turn across
// a triangle, its specular exponent and weight, its maps, the lights), never by
// rendering the models. The error model, its fit and where it is trusted:
// docs/bench.md, "--shading auto". Pure CPU.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/shading_models.h"
#include "shading/auto_triangle_terms.h"

namespace vkphong {

// What the decision reads of one draw, seen from the camera.
struct DrawFeatures {
  size_t triangles = 0, vertices = 0;
  double pixels = 0;        // projected area of the draw's visible side, pixels (its fragments)
  double triangle_px = 0;   // mean projected area of one of those triangles, pixels
  size_t visible_triangles = 0;  // the visible side's triangles (centre in the frame)
  double edge_px = 0;       // the sum of their projected perimeters, pixels
  // The fragment shader invocations lavapipe runs for them (fragment_invocations):
  // the F of the cost model. `pixels` stays the error's weight.
  double invocations = 0;
  // phi, radians: the mean over the visible triangles of TriangleTerms::phi()
  // (shading/auto_triangle_terms.h): the normal's turn across a triangle, plus
  // the point lights' turn and attenuation for the diffuse, or half the view's
  // and the light's turn where a highlight can be seen on it.
  double normal_angle = 0;
  double highlight_share = 0;  // of the visible triangles, those where a highlight can be seen
  double shininess = 1, specular_share = 0;  // n; max(ks) / (max(kd) + max(ks))
  std::string untrusted;    // why no prediction holds for this draw ("" when one does)
  // Vertex colours or a base, emissive or occlusion map: they vary within a
  // triangle, and flat takes one value a triangle (its centroid's texel, its
  // provoking vertex's colour), an error the model does not predict: flat is
  // not offered for the draw (measured FLIP 0.37 on BoxTextured and
  // BoxVertexColors, whose flat faces predict 0).
  bool colour_varies = false;
};

struct DrawChoice {
  std::string draw;            // the primitive's name
  ShadingModel model = ShadingModel::Phong;
  double predicted_flip = 0;   // its contribution to the frame's mean FLIP
  double predicted_ms = 0;     // its GPU time by the cost model
  std::string note;            // the fallback's reason, if any
  double phi = 0;              // DrawFeatures::normal_angle: what the error model read
  double highlight_share = 0;  // DrawFeatures::highlight_share
  double invocations = 0, pixels = 0;  // DrawFeatures::invocations (its cost's F) and pixels (its error's weight)
};

struct AutoShading {
  double budget = 0;
  std::vector<DrawChoice> draws;  // by primitive index
  // predicted_ms: the draws' ms plus fixed_ms, the fixed costs of the models used (each once).
  double predicted_flip = 0, predicted_ms = 0, fixed_ms = 0;
  double phong_ms = 0;             // the cost model's frame for all-Phong, for comparison
  double decide_ms = 0;            // the time the decision took
};

// `lighting`: what the render adds (an environment, --specular); scene.environment always counts.
DrawFeatures draw_features(const Scene& scene, const Primitive& p, const Camera& camera, int width, int height,
                           const AutoLighting& lighting = {});

// The fragment shader invocations lavapipe runs for `triangles` triangles of
// total projected area `area_px` and total perimeter `edge_px` (pixels):
// llvmpipe shades whole 2x2 quads, so a triangle
// costs its area plus a band along its edges plus a few invocations of its
// own, whatever its size (docs/bench.md, "--shading auto": the fit).
double fragment_invocations(double area_px, double edge_px, size_t triangles);

// The predicted mean FLIP over the draw's own pixels, and its GPU ms, for `model`.
double predicted_draw_flip(const DrawFeatures& f, ShadingModel model);
double predicted_draw_ms(const DrawFeatures& f, ShadingModel model, size_t lights);

// The fixed GPU ms a model adds to the frame, paid once when any draw uses it
// (0 for flat, Gouraud and Phong: the same frame; docs/bench.md).
double model_fixed_ms(ShadingModel model);

// One model a draw may take: its contribution to the frame's mean FLIP, its GPU ms.
struct AutoOption {
  ShadingModel model = ShadingModel::Phong;
  double flip = 0, ms = 0;
};
struct AutoModels {
  std::vector<AutoOption> draws;  // the option each draw got
  double flip = 0, draws_ms = 0, fixed_ms = 0;
};

// Per draw, one of its options (each draw's list holds Phong, at error 0),
// keeping the sum of the flips within the budget and minimising the draws' ms
// plus the fixed ms of each model used: the greedy of decide_auto_shading over
// every set of models that holds Phong, the cheapest frame taken.
AutoModels choose_auto_models(const std::vector<std::vector<AutoOption>>& options, double budget);

AutoShading decide_auto_shading(const Scene& scene, const Camera& camera, int width, int height, double budget,
                                const AutoLighting& lighting = {});

// Gives each primitive the model chosen for it (materials copied where the
// primitives sharing one got different models): render with no --shading after.
void apply_auto_shading(Scene& scene, const AutoShading& decision);

// The model every draw got, when they all got one: render with it as --shading
// (one pipeline, as that model's own render has) rather than per material.
std::optional<ShadingModel> uniform_model(const AutoShading& decision);

// One line a draw: "meshes[0].primitives[0]: gouraud, predicted FLIP 0.0012, 0.35 ms (phi 0.12 rad,
// a highlight seen on 40% of its triangles)", and the totals.
std::string explain(const AutoShading& decision);

}  // namespace vkphong
