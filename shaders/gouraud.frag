#version 450
// Gouraud shading: the interpolated vertex colour, nothing else per fragment.
#extension GL_GOOGLE_include_directive : require
#include "outputs.glsl"

layout(location = 0) in vec3 in_front;
layout(location = 1) in vec3 in_back;
#ifdef VKPHONG_AOV
layout(location = 2) in vec3 in_front_terms[5];
layout(location = 7) in vec3 in_back_terms[5];
layout(location = 12) in vec3 in_normal;
layout(location = 13) in float in_depth;
#endif

void main() {
#ifdef VKPHONG_AOV
  vec3 t[5];
  for (int i = 0; i < 5; ++i) t[i] = gl_FrontFacing ? in_front_terms[i] : in_back_terms[i];
  vec3 N = normalize(gl_FrontFacing ? in_normal : -in_normal);
  write_outputs(gl_FrontFacing ? in_front : in_back, t[0], t[1], t[2], t[3], t[4], N, in_depth);
#else
  write_outputs(gl_FrontFacing ? in_front : in_back, vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), 0.0);
#endif
}
