// The floating-point type of the lighting arithmetic, chosen per shader build
// by -DVKPHONG_PRECISION=16|32|64 (--precision fp16|fp32|fp64). Inputs arrive
// as float and are converted once; results leave as float.
#ifndef VKPHONG_PRECISION
#define VKPHONG_PRECISION 32
#endif

#if VKPHONG_PRECISION == 16
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#define real float16_t
#define real3 f16vec3
#elif VKPHONG_PRECISION == 64
#define real double
#define real3 dvec3
#else
#define real float
#define real3 vec3
#endif

#if VKPHONG_PRECISION == 64
// GLSL has no exp2/log2 for double: evaluate them to full double precision.
// log2(c) = e + ln(m)/ln 2 with c = m 2^e, m in [1/sqrt2, sqrt2), and
// ln(m) = 2 atanh(s), s = (m - 1)/(m + 1), |s| < 0.172: 11 odd terms leave < 1e-18.
double real_log2(double c) {
  int e;
  double m = frexp(c, e);
  if (m < 0.7071067811865476LF) { m *= 2.0LF; e -= 1; }
  double s = (m - 1.0LF) / (m + 1.0LF), s2 = s * s, term = s, sum = 0.0LF;
  for (int k = 1; k <= 21; k += 2) { sum += term / double(k); term *= s2; }
  return double(e) + 2.0LF * sum * 1.4426950408889634LF;
}
// 2^x = 2^k e^(f ln 2), k = round(x), |f ln 2| <= 0.347: 20 Taylor terms leave < 1e-20.
double real_exp2(double x) {
  x = clamp(x, -1100.0LF, 1100.0LF);  // beyond: 0 or overflow either way; keeps k an int
  double k = floor(x + 0.5LF), r = (x - k) * 0.6931471805599453LF, term = 1.0LF, sum = 1.0LF;
  for (int i = 1; i <= 20; ++i) { term *= r / double(i); sum += term; }
  return ldexp(sum, int(k));
}
#else
real real_log2(real c) { return log2(c); }
real real_exp2(real x) { return exp2(x); }
#endif
