// The environment light's evaluation (docs/lighting.md, "Light from the
// environment"), included by lighting.glsl; its fp64 twin, by quadrature, is
// renderer/reference/environment.cpp. The buffer is written once per frame's
// environment by renderer/frame/environment_pass.cpp's compute passes:
//   [0, 9)   the SH coefficients (l <= 2) of the radiance, rgb
//   [9]      x, y: the top level's width and height, z: the level count
//   [10, ..) the prefiltered lobe levels, level k (width W0 >> k) holding the
//            lobe average of exponent m_k = (W_k / 8)^2, rows top to bottom.
// Without kEnvironment every call folds away.
#ifndef VKPHONG_ENVIRONMENT_GLSL
#define VKPHONG_ENVIRONMENT_GLSL
#include "gpu_types.h"

layout(set = 0, binding = kBindingEnvironment, std430) readonly buffer EnvironmentBlock { vec4 environment[]; };

const float kEnvironmentPi = 3.14159265358979;

// E(N)/pi from the SH coefficients (Ramamoorthi & Hanrahan 2001).
vec3 environment_irradiance(vec3 d) {
  const float a0 = 1.0, a1 = 2.0 / 3.0, a2 = 0.25;  // A_l / pi
  vec3 e = a0 * 0.282094792 * environment[0].rgb;
  e += a1 * 0.488602512 * (d.y * environment[1].rgb + d.z * environment[2].rgb + d.x * environment[3].rgb);
  e += a2 * (1.092548431 * (d.x * d.y * environment[4].rgb + d.y * d.z * environment[5].rgb +
                            d.x * d.z * environment[7].rgb) +
             0.315391565 * (3.0 * d.z * d.z - 1.0) * environment[6].rgb +
             0.546274215 * (d.x * d.x - d.y * d.y) * environment[8].rgb);
  return max(e, vec3(0.0));
}

// The Phong-equivalent exponent of the material's lobe about R: n for Phong,
// n/4 for Blinn (N.H = cos(theta/2) near the peak: cos^n(theta/2) ~ cos^(n/4) theta).
float environment_lobe_exponent(uint model, float n) { return model == kSpecularBlinn ? 0.25 * n : n; }

// THE specular normalisation of the environment term, in one place: the lobe's
// integral over the sphere divided by pi, so that each texel is a directional
// light of intensity L Omega / pi (as for the diffuse term). ks itself already
// carries the material mapping's lobe normalisation.
float environment_lobe_weight(float m) { return 2.0 / (m + 1.0); }

// Level k's texel (x wraps, y clamps).
vec3 environment_texel(uint level, int x, int y) {
  uint w0 = uint(environment[9].x), h0 = uint(environment[9].y);
  uint w = w0 >> level, h = h0 >> level;
  uint first = 10u + ((w0 * h0) >> (2u * level)) * ((1u << (2u * level)) - 1u) * 4u / 3u;  // levels before it
  uint xi = uint((x % int(w) + int(w)) % int(w)), yi = uint(clamp(y, 0, int(h) - 1));
  return environment[first + yi * w + xi].rgb;
}

vec3 environment_bilinear(uint level, vec2 uv) {
  float w = environment[9].x / float(1u << level), h = environment[9].y / float(1u << level);
  vec2 p = uv * vec2(w, h) - 0.5;
  vec2 f = fract(p);
  ivec2 i = ivec2(floor(p));
  return mix(mix(environment_texel(level, i.x, i.y), environment_texel(level, i.x + 1, i.y), f.x),
             mix(environment_texel(level, i.x, i.y + 1), environment_texel(level, i.x + 1, i.y + 1), f.x), f.y);
}

// The lobe average of exponent m about unit R: the two levels around m,
// blended linearly in log2(m) (exact at the levels' exponents).
vec3 environment_lobe(vec3 R, float m) {
  float phi = atan(R.x, -R.z), theta = acos(clamp(R.y, -1.0, 1.0));
  vec2 uv = vec2(phi / (2.0 * kEnvironmentPi) + 0.5, theta / kEnvironmentPi);
  float levels = environment[9].z;
  float lod = log2(environment[9].x / 8.0) - 0.5 * log2(max(m, 1e-6));
  lod = clamp(lod, 0.0, levels - 1.0);
  uint k = uint(floor(lod));
  uint k1 = min(k + 1u, uint(levels) - 1u);
  return mix(environment_bilinear(k, uv), environment_bilinear(k1, uv), lod - float(k));
}
#endif
