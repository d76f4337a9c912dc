#version 450
// Phong shading: pass the world-space position and normal on; the model runs per fragment.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#define VKPHONG_FLAT_CONSTANTS_OUT
#include "flat_constants.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;       // TEXCOORD_0, TEXCOORD_1
layout(location = 4) in vec4 in_tangent;  // normal maps only

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec4 out_color;
layout(location = 3) out vec4 out_uv;
layout(location = 4) out vec4 out_tangent;

void main() {
  out_position = in_position;
  out_normal = in_normal;
  out_color = in_color;
  out_uv = in_uv;
  out_tangent = in_tangent;
  write_flat_constants();
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
