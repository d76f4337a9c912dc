// The cost model fitted per shading model by ordinary least squares:
//   t ~ t0 + a * vertices + b * fragments * lights                 ("issue" form)
//   t ~ t0 + a * vertices + c * vertices * lights + b * fragments * lights  ("per-light vertex" form)
// vertices = vertex-shader invocations, fragments = fragment-shader
// invocations (both exact, from the pipeline statistics). The second form has
// the term per-vertex lighting pays per light; both are reported.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vkphong::bench {

struct CostSample {
  double ms = 0;          // the frame time (median)
  double vertices = 0, fragments = 0, lights = 0;
};

struct CostFit {
  bool per_light_vertex_term = false;
  double t0 = 0, a = 0, c = 0, b = 0;  // ms, ms/vertex, ms/(vertex*light), ms/(fragment*light)
  std::vector<double> residuals;       // measured - fitted, ms, in sample order
  double rms_residual = 0, max_abs_residual = 0, r2 = 0;
  size_t samples = 0;
  double predict(double vertices, double fragments, double lights) const {
    return t0 + a * vertices + c * vertices * lights + b * fragments * lights;
  }
};

// nullopt when there are fewer samples than unknowns or the system is singular.
std::optional<CostFit> fit_cost_model(const std::vector<CostSample>& samples, bool per_light_vertex_term);

// Least squares of y against the columns of x (row-major, n rows of k): the
// k coefficients, or nullopt when X^T X is singular. Columns are scaled first.
std::optional<std::vector<double>> least_squares(const std::vector<std::vector<double>>& x, const std::vector<double>& y);

// The vertex count at which `per_vertex` (Gouraud) stops being cheaper than
// `per_fragment` (Phong), at the given fragments and lights: the V where the
// two fits are equal. nullopt when the lines do not cross at V > 0.
std::optional<double> crossover_vertices(const CostFit& per_vertex, const CostFit& per_fragment, double fragments,
                                         double lights);

}  // namespace vkphong::bench
