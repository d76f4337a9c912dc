#include "bench/cost_model.h"

#include <algorithm>
#include <cmath>

namespace vkphong::bench {

std::optional<std::vector<double>> least_squares(const std::vector<std::vector<double>>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  if (n == 0) return std::nullopt;
  const size_t k = x[0].size();
  // A cost model has a handful of terms; the bound also tells GCC that k + 1 cannot wrap
  // (without it -Walloc-size-larger-than warns on the matrix below).
  constexpr size_t kMaxTerms = 64;
  if (k == 0 || k > kMaxTerms || n < k) return std::nullopt;
  std::vector<double> scale(k, 0.0);
  for (const auto& row : x)
    for (size_t j = 0; j < k; ++j) scale[j] = std::max(scale[j], std::abs(row[j]));
  for (double& s : scale)
    if (s == 0) s = 1;
  // Normal equations on the scaled columns, solved by Gaussian elimination with partial pivoting.
  std::vector<std::vector<double>> m(k, std::vector<double>(k + 1, 0.0));
  for (size_t r = 0; r < n; ++r)
    for (size_t i = 0; i < k; ++i) {
      const double xi = x[r][i] / scale[i];
      for (size_t j = 0; j < k; ++j) m[i][j] += xi * x[r][j] / scale[j];
      m[i][k] += xi * y[r];
    }
  for (size_t col = 0; col < k; ++col) {
    size_t pivot = col;
    for (size_t r = col + 1; r < k; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    if (std::abs(m[pivot][col]) < 1e-12 * std::max(1.0, std::abs(m[0][0]))) return std::nullopt;
    std::swap(m[col], m[pivot]);
    for (size_t r = 0; r < k; ++r) {
      if (r == col) continue;
      const double f = m[r][col] / m[col][col];
      for (size_t j = col; j <= k; ++j) m[r][j] -= f * m[col][j];
    }
  }
  std::vector<double> beta(k);
  for (size_t i = 0; i < k; ++i) beta[i] = m[i][k] / m[i][i] / scale[i];
  return beta;
}

std::optional<CostFit> fit_cost_model(const std::vector<CostSample>& samples, bool per_light_vertex_term) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (const auto& s : samples) {
    if (per_light_vertex_term)
      x.push_back({1.0, s.vertices, s.vertices * s.lights, s.fragments * s.lights});
    else
      x.push_back({1.0, s.vertices, s.fragments * s.lights});
    y.push_back(s.ms);
  }
  auto beta = least_squares(x, y);
  if (!beta) return std::nullopt;
  CostFit f;
  f.per_light_vertex_term = per_light_vertex_term;
  f.t0 = (*beta)[0];
  f.a = (*beta)[1];
  if (per_light_vertex_term) {
    f.c = (*beta)[2];
    f.b = (*beta)[3];
  } else {
    f.b = (*beta)[2];
  }
  f.samples = samples.size();
  double mean = 0;
  for (double v : y) mean += v / double(y.size());
  double ss_res = 0, ss_tot = 0;
  for (const auto& s : samples) {
    const double r = s.ms - f.predict(s.vertices, s.fragments, s.lights);
    f.residuals.push_back(r);
    ss_res += r * r;
    ss_tot += (s.ms - mean) * (s.ms - mean);
    f.max_abs_residual = std::max(f.max_abs_residual, std::abs(r));
  }
  f.rms_residual = std::sqrt(ss_res / double(samples.size()));
  f.r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
  return f;
}

std::optional<double> crossover_vertices(const CostFit& g, const CostFit& p, double fragments, double lights) {
  // g.t0 + (g.a + g.c L) V + g.b F L = p.t0 + (p.a + p.c L) V + p.b F L
  const double slope = (g.a + g.c * lights) - (p.a + p.c * lights);
  const double offset = (p.t0 - g.t0) + (p.b - g.b) * fragments * lights;
  if (slope <= 0 || offset <= 0) return std::nullopt;
  return offset / slope;
}

}  // namespace vkphong::bench
