#version 450
// Hybrid shading, per triangle: flags the sides (front, back) of the triangle
// on which a highlight above kHighlightThreshold can fall (highlight_bound.glsl);
// hybrid.frag evaluates the specular per fragment there only. Every varying
// of hybrid.vert passes through unchanged.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "highlight_bound.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

#ifdef VKPHONG_AOV
layout(location = 0) in vec3 in_front_terms[][5];
layout(location = 5) in vec3 in_back_terms[][5];
layout(location = 10) in vec4 in_normal_depth[];
layout(location = 0) out vec3 out_front_terms[5];
layout(location = 5) out vec3 out_back_terms[5];
layout(location = 10) out vec4 out_normal_depth;
#else
layout(location = 0) in vec3 in_front_rest[];
layout(location = 1) in vec3 in_back_rest[];
layout(location = 2) in vec3 in_front_specular[];
layout(location = 3) in vec3 in_back_specular[];
layout(location = 4) in vec3 in_front_textured[];
layout(location = 5) in vec3 in_back_textured[];
layout(location = 0) out vec3 out_front_rest;
layout(location = 1) out vec3 out_back_rest;
layout(location = 2) out vec3 out_front_specular;
layout(location = 3) out vec3 out_back_specular;
layout(location = 4) out vec3 out_front_textured;
layout(location = 5) out vec3 out_back_textured;
#endif
layout(location = 11) in vec4 in_uv[];
layout(location = 12) in vec4 in_position_alpha[];
layout(location = 13) in vec3 in_raw_normal[];
layout(location = 14) in vec3 in_color[];
layout(location = 11) out vec4 out_uv;
layout(location = 12) out vec4 out_position_alpha;
layout(location = 13) out vec3 out_raw_normal;
// Bit 0: the front side is flagged; bit 1: the back side.
layout(location = 14) flat out uint out_flags;
layout(location = 15) out vec3 out_color;

void main() {
  Material m = material;
  vec3 P[3] = vec3[3](in_position_alpha[0].xyz, in_position_alpha[1].xyz, in_position_alpha[2].xyz);
  vec3 N[3] = vec3[3](in_raw_normal[0], in_raw_normal[1], in_raw_normal[2]);
  uint flags = highlight_possible(m, P, N, false) ? 1u : 0u;
  // Back faces are drawn for double-sided materials only.
  if ((kUber || kDoubleSided) && m.flags.z != 0u && highlight_possible(m, P, N, true)) flags |= 2u;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    gl_PrimitiveID = gl_PrimitiveIDIn;  // hybrid.frag reads the face normal by it, as phong.frag does
#ifdef VKPHONG_AOV
    for (int k = 0; k < 5; ++k) {
      out_front_terms[k] = in_front_terms[i][k];
      out_back_terms[k] = in_back_terms[i][k];
    }
    out_normal_depth = in_normal_depth[i];
#else
    out_front_rest = in_front_rest[i];
    out_back_rest = in_back_rest[i];
    out_front_specular = in_front_specular[i];
    out_back_specular = in_back_specular[i];
    out_front_textured = in_front_textured[i];
    out_back_textured = in_back_textured[i];
#endif
    out_uv = in_uv[i];
    out_position_alpha = in_position_alpha[i];
    out_raw_normal = in_raw_normal[i];
    out_color = in_color[i];
    out_flags = flags;
    EmitVertex();
  }
  EndPrimitive();
}
