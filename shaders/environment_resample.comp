#version 460
#extension GL_GOOGLE_include_directive : require
// One level's map: the loaded environment averaged (solid-angle weighted) over
// each output texel's rectangle; the nearest texel where it holds none.
#include "environment_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  uvec2 o = gl_GlobalInvocationID.xy;
  uint sw = pass.a.x, sh = pass.a.y, ow = pass.b.x, oh = pass.b.y;
  if (o.x >= ow || o.y >= oh) return;
  uint x0 = (o.x * sw) / ow, x1 = max(((o.x + 1u) * sw) / ow, x0 + 1u);
  uint y0 = (o.y * sh) / oh, y1 = max(((o.y + 1u) * sh) / oh, y0 + 1u);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (uint y = y0; y < y1; ++y) {
    float w = env_solid_angle(sw, sh, y);
    for (uint x = x0; x < x1; ++x) sum += w * source[pass.a.z + y * sw + x].rgb;
    weight += w * float(x1 - x0);
  }
  levels[pass.b.z + o.y * ow + o.x] = vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0);
}
