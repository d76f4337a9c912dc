#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vkphong {

const char* to_string(Interpolation i) {
  switch (i) {
    case Interpolation::Step: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::CubicSpline: return "CUBICSPLINE";
  }
  return "?";
}

const char* to_string(AnimatedPath p) {
  switch (p) {
    case AnimatedPath::Translation: return "translation";
    case AnimatedPath::Rotation: return "rotation";
    case AnimatedPath::Scale: return "scale";
    case AnimatedPath::Weights: return "weights";
  }
  return "?";
}

std::string format_seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

std::string sampler_problem(const AnimationSampler& s) {
  if (s.times.empty()) return "has no keys";
  if (s.width == 0) return "has values of no components";
  const size_t per_key = s.width * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
  if (s.values.size() != s.times.size() * per_key)
    return "has " + std::to_string(s.values.size() / s.width) + " output values for " + std::to_string(s.times.size()) +
           " keys (expected " + std::to_string(s.times.size() * per_key / s.width) + ")";
  for (size_t i = 0; i < s.times.size(); ++i) {
    if (!std::isfinite(s.times[i])) return "key time " + std::to_string(i) + " is not finite";
    if (i > 0 && !(s.times[i] > s.times[i - 1]))
      return "key times are not strictly increasing (key " + std::to_string(i) + ")";
  }
  for (double v : s.values)
    if (!std::isfinite(v)) return "has a value that is not finite";
  return "";
}

namespace {

using Values = std::vector<double>;

// Value `k` (for CUBICSPLINE: part 0 in-tangent, 1 value, 2 out-tangent).
const double* value_at(const AnimationSampler& s, size_t k, int part) {
  const size_t parts = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
  return &s.values[(k * parts + size_t(s.interpolation == Interpolation::CubicSpline ? part : 0)) * s.width];
}

void normalise(Values& q) {
  double n = 0.0;
  for (double c : q) n += c * c;
  n = std::sqrt(n);
  if (n > 0.0 && std::isfinite(n))
    for (double& c : q) c /= n;
  else
    q = {0.0, 0.0, 0.0, 1.0};  // a zero quaternion is no rotation rather than NaN
}

// Spherical linear interpolation from a to b along the shorter arc.
Values slerp(const double* ka, const double* kb, double u) {
  Values va(ka, ka + 4), vb(kb, kb + 4);
  normalise(va);
  normalise(vb);
  const double *a = va.data(), *b = vb.data();
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const double sign = dot < 0.0 ? -1.0 : 1.0;  // q and -q are one rotation: take the nearer
  dot *= sign;
  double wa = 1.0 - u, wb = u;
  if (dot < 0.9999995) {  // else nearly equal: linear is exact to double rounding and avoids 0/0
    const double theta = std::acos(std::min(dot, 1.0));
    const double st = std::sin(theta);
    wa = std::sin((1.0 - u) * theta) / st;
    wb = std::sin(u * theta) / st;
  }
  Values q(4);
  for (int c = 0; c < 4; ++c) q[size_t(c)] = wa * a[c] + sign * wb * b[c];
  return q;
}

// Appendix C: p(u) = (2u^3 - 3u^2 + 1) v0 + (u^3 - 2u^2 + u) dt b0 + (-2u^3 + 3u^2) v1 + (u^3 - u^2) dt a1.
Values hermite(const AnimationSampler& s, size_t k, double u, double dt) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const double *v0 = value_at(s, k, 1), *b0 = value_at(s, k, 2), *v1 = value_at(s, k + 1, 1), *a1 = value_at(s, k + 1, 0);
  Values out(s.width);
  for (size_t c = 0; c < s.width; ++c) out[c] = h00 * v0[c] + h10 * dt * b0[c] + h01 * v1[c] + h11 * dt * a1[c];
  return out;
}

}  // namespace

namespace {

Values sample_unnormalised(const AnimationSampler& s, double t, bool rotation) {
  const size_t n = s.times.size();
  auto key_value = [&](size_t k) { return Values(value_at(s, k, 1), value_at(s, k, 1) + s.width); };
  if (!(t > s.times.front())) return key_value(0);  // also a NaN t: the first key
  if (t >= s.times.back()) return key_value(n - 1);
  // The interval [times[k], times[k + 1]) holding t.
  const size_t k = size_t(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
  const double dt = s.times[k + 1] - s.times[k];
  const double u = (t - s.times[k]) / dt;
  switch (s.interpolation) {
    case Interpolation::Step: return key_value(k);
    case Interpolation::CubicSpline: return hermite(s, k, u, dt);
    case Interpolation::Linear: break;
  }
  if (rotation) return slerp(value_at(s, k, 1), value_at(s, k + 1, 1), u);
  Values out(s.width);
  for (size_t c = 0; c < s.width; ++c) out[c] = (1.0 - u) * value_at(s, k, 1)[c] + u * value_at(s, k + 1, 1)[c];
  return out;
}

}  // namespace

Values sample(const AnimationSampler& s, double t, bool rotation) {
  Values out = sample_unnormalised(s, t, rotation);
  if (rotation) normalise(out);  // keys too: a file's quaternions need not be unit
  return out;
}

double Animation::start() const {
  double t = INFINITY;
  for (const AnimationChannel& c : channels) t = std::min(t, samplers[size_t(c.sampler)].times.front());
  return std::isfinite(t) ? t : 0.0;
}

double Animation::end() const {
  double t = -INFINITY;
  for (const AnimationChannel& c : channels) t = std::max(t, samplers[size_t(c.sampler)].times.back());
  return std::isfinite(t) ? t : 0.0;
}

}  // namespace vkphong
