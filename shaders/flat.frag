#version 450
// Flat shading: one colour per triangle, not interpolated.
layout(location = 0) flat in vec3 in_front;
layout(location = 1) flat in vec3 in_back;
layout(location = 0) out vec4 out_color;

void main() {
  out_color = vec4(gl_FrontFacing ? in_front : in_back, 1.0);
}
