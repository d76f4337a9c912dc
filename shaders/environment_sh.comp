#version 460
#extension GL_GOOGLE_include_directive : require
// The nine SH coefficients (l <= 2) of one level's map (at most 64x32
// texels): one invocation sums them all, in texel order, as the CPU's
// reference::sh9_project does (~2k texels: microseconds).
#include "environment_common.glsl"
layout(local_size_x = 1) in;

void basis(vec3 d, out float y[9]) {
  y[0] = 0.282094792;
  y[1] = 0.488602512 * d.y;
  y[2] = 0.488602512 * d.z;
  y[3] = 0.488602512 * d.x;
  y[4] = 1.092548431 * d.x * d.y;
  y[5] = 1.092548431 * d.y * d.z;
  y[6] = 0.315391565 * (3.0 * d.z * d.z - 1.0);
  y[7] = 1.092548431 * d.x * d.z;
  y[8] = 0.546274215 * (d.x * d.x - d.y * d.y);
}

void main() {
  uint w = pass.a.x, h = pass.a.y;
  vec3 acc[9];
  for (int k = 0; k < 9; ++k) acc[k] = vec3(0.0);
  for (uint t = 0u; t < w * h; ++t) {
    uint x = t % w, y = t / w;
    vec3 d = env_direction((float(x) + 0.5) / float(w), (float(y) + 0.5) / float(h));
    float b[9];
    basis(d, b);
    vec3 L = env_solid_angle(w, h, y) * levels[pass.a.z + t].rgb;
    for (int k = 0; k < 9; ++k) acc[k] += b[k] * L;
  }
  for (int k = 0; k < 9; ++k) result[k] = vec4(acc[k], 0.0);
}
