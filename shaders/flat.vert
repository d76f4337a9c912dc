#version 450
// Flat shading: the model once per triangle, at its centroid with its geometric
// normal. Every vertex of a triangle carries the same centroid and normal (the
// flat vertex stream is unshared), so all three compute the same value.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_centroid;
layout(location = 2) in vec3 in_face_normal;
layout(location = 3) in vec4 in_color;  // the mean of the triangle's vertex colours

layout(location = 0) flat out vec3 out_front;
layout(location = 1) flat out vec3 out_back;

void main() {
  Material m = materials[draw.material];
  out_front = total(shade(m, in_centroid, in_face_normal, frame.eye.xyz, in_color.rgb));
  out_back = m.flags.z != 0u ? total(shade(m, in_centroid, -in_face_normal, frame.eye.xyz, in_color.rgb)) : out_front;
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
