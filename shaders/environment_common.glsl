// What the environment's compute passes share (renderer/frame/environment_pass.cpp):
// the direction convention of renderer/image/environment_map.h and the buffers.
#ifndef VKPHONG_ENVIRONMENT_COMMON_GLSL
#define VKPHONG_ENVIRONMENT_COMMON_GLSL
const float kEnvPi = 3.14159265358979;

// The texel centre (x + 0.5, y + 0.5) of a W x H map as a unit direction.
vec3 env_direction(float u, float v) {
  float phi = 2.0 * kEnvPi * (u - 0.5), theta = kEnvPi * v;
  return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}
// The exact solid angle of a texel in row y.
float env_solid_angle(uint w, uint h, uint y) {
  return 2.0 * kEnvPi / float(w) * (cos(kEnvPi * float(y) / float(h)) - cos(kEnvPi * float(y + 1u) / float(h)));
}

layout(set = 0, binding = 0, std430) readonly buffer SourceBlock { vec4 source[]; };  // the map as loaded
layout(set = 0, binding = 1, std430) buffer LevelsBlock { vec4 levels[]; };           // it averaged per level
layout(set = 0, binding = 2, std430) buffer OutputBlock { vec4 result[]; };           // environment.glsl's buffer
// a: source (or level) width, height, its first element; b: output width, height, first element, exponent bits.
layout(push_constant) uniform PassBlock { uvec4 a; uvec4 b; } pass;
#endif
