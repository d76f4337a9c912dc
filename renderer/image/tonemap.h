// The tone curves of the PNG preview (png.h), applied to linear Rec. 709 values
// after the exposure and before the sRGB encoding. The EXR never passes
// through them: it stays linear.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace vkphong {

enum class ToneCurve {
  Clamp,    // each channel clamped to [0, 1]: values above 1 are flat white
  Neutral,  // Khronos PBR Neutral: identity up to a peak of 0.76, highlights compressed towards 1
};

std::optional<ToneCurve> parse_tone_curve(const std::string& name);  // "clamp", "neutral"
const char* to_string(ToneCurve curve);

using LinearRgb = std::array<double, 3>;

// Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral's specification),
// on a non-negative colour (negative channels are taken as 0), F90 = 0.04,
// Ks = 0.8 - F90, Kd = 0.15:
//   x = min(R, G, B);  f = x - x^2 / (4 F90) when x <= 2 F90, else F90
//   p = max(R, G, B) - f
//   p <= Ks: out = c - f
//   else:    pn = 1 - (1 - Ks)^2 / (p + 1 - 2 Ks),  g = 1 / (Kd (p - pn) + 1),
//            out = (c - f) (pn / p) g + pn (1 - g)
// The result lies in [0, 1].
LinearRgb pbr_neutral(LinearRgb c);

// The curve on one colour; Clamp clamps each channel to [0, 1].
LinearRgb apply_tone_curve(ToneCurve curve, const LinearRgb& c);

}  // namespace vkphong
