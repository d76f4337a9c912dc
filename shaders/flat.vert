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
layout(location = 4) in vec2 in_uv;     // the mean of the triangle's texture coordinates

layout(location = 0) flat out vec3 out_front;
layout(location = 1) flat out vec3 out_back;
// What the texel multiplies (ambient + diffuse), the centroid's coordinates, COLOR_0's alpha.
layout(location = 14) flat out vec3 out_front_textured;
layout(location = 15) flat out vec3 out_back_textured;
layout(location = 16) flat out vec2 out_uv;
layout(location = 17) flat out float out_alpha;
#ifdef VKPHONG_AOV
layout(location = 2) flat out vec3 out_front_terms[5];  // emission, ambient, diffuse, specular, transmitted
layout(location = 7) flat out vec3 out_back_terms[5];
layout(location = 12) flat out vec3 out_normal;
layout(location = 13) out float out_depth;  // per pixel: depth is geometry, not shading

void write_terms(LightingTerms t, bool back) {
  vec3 terms[5] = vec3[5](t.emission, t.ambient, t.diffuse, t.specular, t.transmitted);
  for (int i = 0; i < 5; ++i) {
    if (back) out_back_terms[i] = terms[i];
    else out_front_terms[i] = terms[i];
  }
}
#endif

void main() {
  Material m = material;
  LightingTerms front = shade(m, in_centroid, in_face_normal, frame.eye.xyz, in_color.rgb);
  LightingTerms back = (kUber || kDoubleSided) && m.flags.z != 0u ? shade(m, in_centroid, -in_face_normal, frame.eye.xyz, in_color.rgb) : front;
  out_front = total(front);
  out_back = total(back);
  out_front_textured = front.ambient + front.diffuse;
  out_back_textured = back.ambient + back.diffuse;
  out_uv = in_uv;
  out_alpha = in_color.a;
#ifdef VKPHONG_AOV
  write_terms(front, false);
  write_terms(back, true);
  out_normal = in_face_normal;
  out_depth = dot(in_position - frame.eye.xyz, frame.view_axis.xyz);
#endif
  gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
