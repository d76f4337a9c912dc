// The colour spaces FLIP (Andersson et al. 2020) works in, with the constants
// of its reference implementation so that vkphong's figures agree with it:
// linear sRGB primaries, CIE XYZ with a D65 white, the opponent space YCxCz
// (where the contrast sensitivity filters apply), CIELAB with the Hunt
// adjustment (where colour differences are measured) and the HyAB distance.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace vkphong::flip {

struct Colour {
  float x = 0, y = 0, z = 0;
};

// D65 white in XYZ (Y = 1) and its reciprocal, as the reference spells them.
inline constexpr Colour kD65{0.950428545f, 1.0f, 1.088900371f};
inline constexpr Colour kInvD65{1.052156925f, 1.0f, 0.918357670f};

inline float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

inline float luminance(const Colour& rgb) { return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z; }

inline Colour linear_rgb_to_xyz(const Colour& c) {
  // Exact rationals of the sRGB-to-XYZ matrix (D65).
  return {(10135552.0f / 24577794.0f) * c.x + (8788810.0f / 24577794.0f) * c.y + (4435075.0f / 24577794.0f) * c.z,
          (2613072.0f / 12288897.0f) * c.x + (8788810.0f / 12288897.0f) * c.y + (887015.0f / 12288897.0f) * c.z,
          (1425312.0f / 73733382.0f) * c.x + (8788810.0f / 73733382.0f) * c.y + (70074185.0f / 73733382.0f) * c.z};
}

inline Colour xyz_to_linear_rgb(const Colour& c) {
  return {3.241003275f * c.x - 1.537398934f * c.y - 0.498615861f * c.z,
          -0.969224334f * c.x + 1.875930071f * c.y + 0.041554224f * c.z,
          0.055639423f * c.x - 0.204011202f * c.y + 1.057148933f * c.z};
}

// YCxCz: Y = 116 y - 16 (a linear stand-in for L*), Cx = 500 (x - y), Cz = 200 (y - z),
// on XYZ divided by the white. Linear in XYZ, so filtering commutes with it.
inline Colour xyz_to_ycxcz(const Colour& c) {
  const float x = c.x * kInvD65.x, y = c.y * kInvD65.y, z = c.z * kInvD65.z;
  return {116.0f * y - 16.0f, 500.0f * (x - y), 200.0f * (y - z)};
}

inline Colour ycxcz_to_xyz(const Colour& c) {
  const float y = (c.x + 16.0f) / 116.0f;
  return {(y + c.y / 500.0f) * kD65.x, y * kD65.y, (y - c.z / 200.0f) * kD65.z};
}

// The cube root of t > 0, correctly rounded (measured on every float in
// [0.008, 4]; std::cbrt's float version is not, and took a third of LDR-FLIP's
// time, six a pixel): a first guess from the bits (the exponent divided by
// three; within 4 %), then two of Halley's steps, each cubing the error, the
// last in double.
inline float cube_root(float t) {
  uint32_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits = bits / 3 + 709921077u;
  float y;
  std::memcpy(&y, &bits, sizeof y);
  const float y3 = y * y * y;
  y *= (y3 + 2.0f * t) / (2.0f * y3 + t);
  const double d = y, d3 = d * d * d;
  return float(d * (d3 + 2.0 * double(t)) / (2.0 * d3 + double(t)));
}

inline float lab_f(float t) {
  constexpr float delta = 6.0f / 29.0f;
  return t > delta * delta * delta ? cube_root(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
}

inline Colour xyz_to_lab(const Colour& c) {
  const float fx = lab_f(c.x * kInvD65.x), fy = lab_f(c.y * kInvD65.y), fz = lab_f(c.z * kInvD65.z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// The Hunt effect: chroma looks weaker in the dark, so a and b are scaled by L/100.
inline Colour hunt_adjusted(const Colour& lab) { return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z}; }

// HyAB (Abasi et al. 2020): city-block in lightness plus Euclidean in chroma,
// which tracks large colour differences better than Delta E.
inline float hyab(const Colour& a, const Colour& b) {
  const float da = a.y - b.y, db = a.z - b.z;
  return std::fabs(a.x - b.x) + std::sqrt(da * da + db * db);
}

// The largest Hunt-adjusted HyAB distance between two sRGB colours, raised to
// `exponent`: the distance between pure green and pure blue.
float max_colour_distance(float exponent);

}  // namespace vkphong::flip
