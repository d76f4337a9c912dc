#version 450
// Gouraud shading: the interpolated vertex colour, nothing else per fragment.
layout(location = 0) in vec3 in_front;
layout(location = 1) in vec3 in_back;
layout(location = 0) out vec4 out_color;

void main() {
  out_color = vec4(gl_FrontFacing ? in_front : in_back, 1.0);
}
