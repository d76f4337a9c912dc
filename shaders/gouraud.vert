#version 450
// Gouraud shading: the model at each vertex with its normal; colours are interpolated.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;

layout(location = 0) out vec3 out_front;
layout(location = 1) out vec3 out_back;

void main() {
  Material m = materials[draw.material];
  vec3 N = normalize(in_normal);  // the loader guarantees a usable vertex normal
  out_front = total(shade(m, in_position, N, frame.eye.xyz, in_color.rgb));
  // A back face is only drawn for double-sided materials, lit with the flipped normal.
  out_back = m.flags.z != 0u ? total(shade(m, in_position, -N, frame.eye.xyz, in_color.rgb)) : out_front;
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
