#version 460
#extension GL_GOOGLE_include_directive : require
// One exponent level: every output direction R gets the environment's average
// weighted by the lobe max(R.w, 0)^m over the level's own averaged map, the
// weights normalised by their own sum (so a constant environment comes back
// exactly). Only texels where the lobe exceeds kLobeCut of its peak are
// visited: the rows within theta_max of R and, per row, the azimuths within
// the spherical-distance bound.
#include "environment_common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

const float kLobeCut = 1e-3;

void main() {
  uvec2 o = gl_GlobalInvocationID.xy;
  uint w = pass.b.x, h = pass.b.y;
  if (o.x >= w || o.y >= h) return;
  float m = uintBitsToFloat(pass.b.w);
  vec3 R = env_direction((float(o.x) + 0.5) / float(w), (float(o.y) + 0.5) / float(h));
  float cos_max = exp(log(kLobeCut) / m);  // m >= 1 on every level
  float theta_max = acos(cos_max);
  float theta_r = kEnvPi * (float(o.y) + 0.5) / float(h);
  int row0 = max(int(floor((theta_r - theta_max) / kEnvPi * float(h))) - 1, 0);
  int row1 = min(int(ceil((theta_r + theta_max) / kEnvPi * float(h))) + 1, int(h) - 1);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int y = row0; y <= row1; ++y) {
    float theta = kEnvPi * (float(y) + 0.5) / float(h);
    float omega = env_solid_angle(w, h, uint(y));
    // cos(d) = cos a cos b + sin a sin b cos(dphi) >= cos_max bounds dphi.
    float s = sin(theta) * sin(theta_r);
    float bound = s > 1e-6 ? (cos_max - cos(theta) * cos(theta_r)) / s : -2.0;
    int half_span = bound <= -1.0 ? int(w) : int(ceil(acos(min(bound, 1.0)) / (2.0 * kEnvPi) * float(w))) + 1;
    half_span = min(half_span, int(w) / 2);
    // The row's directions by rotating (sin phi, cos phi) one texel at a time,
    // not a sin and cos per texel.
    float st = sin(theta), ct = cos(theta), step = 2.0 * kEnvPi / float(w);
    float phi = step * (float(int(o.x) - half_span) + 0.5) - kEnvPi;
    vec2 sc = vec2(sin(phi), cos(phi)), turn = vec2(sin(step), cos(step));
    uint x = uint((int(o.x) - half_span + 2 * int(w)) % int(w));
    for (int dx = -half_span; dx < half_span + int(w % 2u); ++dx) {
      float c = dot(R, vec3(st * sc.x, ct, -st * sc.y));
      if (c > 0.0) {
        float k = omega * exp2(m * log2(c));
        sum += k * levels[pass.a.z + uint(y) * w + x].rgb;
        weight += k;
      }
      sc = vec2(sc.x * turn.y + sc.y * turn.x, sc.y * turn.y - sc.x * turn.x);
      x = x + 1u == w ? 0u : x + 1u;
    }
  }
  result[pass.b.z + o.y * w + o.x] = vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0);
}
