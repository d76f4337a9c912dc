#version 450
// Phong shading: the interpolated normal, renormalised (and normal-mapped),
// and the model per fragment with the material's maps applied.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "texturing.glsl"
#include "outputs.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;
layout(location = 4) in vec4 in_tangent;

void main() {
  Material m = materials[draw.material];
  vec4 texel = base_texel(m, in_uv);
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * in_color.a);
  vec3 face = face_normals[draw.first_triangle + gl_PrimitiveID].xyz;
  vec3 N = mapped_normal(m, in_uv, usable_normal(in_normal, face), in_tangent);
  if (!gl_FrontFacing) N = -N;  // only double-sided materials draw back faces
  LightingTerms t = shade(textured_material(m, in_uv, texel), in_position, N, frame.eye.xyz, in_color.rgb);
  float depth = dot(in_position - frame.eye.xyz, frame.view_axis.xyz);
  write_outputs(total(t), t.emission, t.ambient, t.diffuse, t.specular, t.transmitted, N, depth);
}
