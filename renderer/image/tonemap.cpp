#include "image/tonemap.h"

#include <algorithm>

namespace vkphong {

std::optional<ToneCurve> parse_tone_curve(const std::string& name) {
  if (name == "clamp") return ToneCurve::Clamp;
  if (name == "neutral") return ToneCurve::Neutral;
  return std::nullopt;
}

const char* to_string(ToneCurve curve) { return curve == ToneCurve::Clamp ? "clamp" : "neutral"; }

LinearRgb pbr_neutral(LinearRgb c) {
  constexpr double kF90 = 0.04, kKs = 0.8 - kF90, kKd = 0.15;
  for (double& v : c) v = std::max(v, 0.0);  // also maps -0 to 0
  const double x = std::min({c[0], c[1], c[2]});
  const double f = x <= 2.0 * kF90 ? x - x * x / (4.0 * kF90) : kF90;
  for (double& v : c) v -= f;
  const double p = std::max({c[0], c[1], c[2]});
  if (p <= kKs) return c;
  const double pn = 1.0 - (1.0 - kKs) * (1.0 - kKs) / (p + 1.0 - 2.0 * kKs);
  const double g = 1.0 / (kKd * (p - pn) + 1.0);
  for (double& v : c) v = v * (pn / p) * g + pn * (1.0 - g);
  return c;
}

LinearRgb apply_tone_curve(ToneCurve curve, const LinearRgb& c) {
  if (curve == ToneCurve::Neutral) return pbr_neutral(c);
  return {std::clamp(c[0], 0.0, 1.0), std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0)};
}

}  // namespace vkphong
