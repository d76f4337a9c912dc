#version 450
// Flat shading: the model once per triangle, at its centroid with its geometric
// normal. The vertices stay shared (phong.vert, the indexed stream); this
// stage lights the triangle once and hands the colour to its three vertices
// as flat outputs (flat.frag).
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "maps.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

// phong.vert's outputs (only the position is used).
layout(location = 0) in vec3 in_position[];

layout(location = 0) flat out vec3 out_front;
layout(location = 1) flat out vec3 out_back;
// What the texel multiplies (ambient + diffuse), the centroid's coordinates, COLOR_0's alpha.
layout(location = 14) flat out vec3 out_front_textured;
layout(location = 15) flat out vec3 out_back_textured;
layout(location = 16) flat out vec4 out_uv;  // the centroid's TEXCOORD_0 (xy) and TEXCOORD_1 (zw)
layout(location = 17) flat out float out_alpha;
// The ambient term alone, for an occlusion map (written only when a material has one).
layout(location = 18) flat out vec3 out_front_ambient;
layout(location = 19) flat out vec3 out_back_ambient;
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
  FlatTriangle tri = flat_triangles[draw.first_triangle + gl_PrimitiveIDIn];
  // The params map read at the centroid; the base colour is applied per fragment.
  Material m = vertex_material(material, tri.uv);
  vec3 face = face_normal(gl_PrimitiveIDIn);
  LightingTerms front = shade(m, tri.center.xyz, face, frame.eye.xyz, tri.color.rgb);
  LightingTerms back = (kUber || kDoubleSided) && m.flags.z != 0u ? shade(m, tri.center.xyz, -face, frame.eye.xyz, tri.color.rgb) : front;
  const vec3 total_front = total(front), total_back = total(back);
  for (int i = 0; i < 3; ++i) {
    // Outputs are undefined after EmitVertex: every vertex writes them all.
    out_front = total_front;
    out_back = total_back;
    out_front_textured = front.ambient + front.diffuse;
    out_back_textured = back.ambient + back.diffuse;
    out_uv = tri.uv;
    out_alpha = tri.color.a;
    out_front_ambient = kOcclusionMaps || kUber ? front.ambient : vec3(0.0);
    out_back_ambient = kOcclusionMaps || kUber ? back.ambient : vec3(0.0);
#ifdef VKPHONG_AOV
    write_terms(front, false);
    write_terms(back, true);
    out_normal = face;
    out_depth = dot(in_position[i] - frame.eye.xyz, frame.view_axis.xyz);
#endif
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
