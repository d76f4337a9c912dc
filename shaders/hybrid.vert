#version 450
// Hybrid shading, per vertex: the whole model as in gouraud.vert, with the
// specular kept apart from the rest (hybrid.frag may replace it per fragment),
// and the position and normal passed on as phong.vert does, for those fragments.
// Locations stay below 15 because everything passes through hybrid.geom, and
// lavapipe's maxGeometryInputComponents is 64 (16 locations): the AOV build
// derives the beauty's parts from the five terms instead of passing them too.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "maps.glsl"
#include "instancing.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;  // TEXCOORD_0, TEXCOORD_1

#ifdef VKPHONG_AOV
layout(location = 0) out vec3 out_front_terms[5];  // emission, ambient, diffuse, specular, transmitted
layout(location = 5) out vec3 out_back_terms[5];
layout(location = 10) out vec4 out_normal_depth;   // the normalised vertex normal; distance along the view axis
#else
// Every term but the specular, summed; the specular; what the texel multiplies (ambient + diffuse).
layout(location = 0) out vec3 out_front_rest;
layout(location = 1) out vec3 out_back_rest;
layout(location = 2) out vec3 out_front_specular;
layout(location = 3) out vec3 out_back_specular;
layout(location = 4) out vec3 out_front_textured;
layout(location = 5) out vec3 out_back_textured;
#endif
layout(location = 11) out vec4 out_uv;  // TEXCOORD_0, TEXCOORD_1
// phong.vert's varyings: world position (w: COLOR_0's alpha), the normal as given (renormalised per fragment).
layout(location = 12) out vec4 out_position_alpha;
layout(location = 13) out vec3 out_raw_normal;
// COLOR_0's rgb, for the per-fragment highlight (it tints a metal's).
layout(location = 14) out vec3 out_color;

#ifdef VKPHONG_AOV
void write_terms(LightingTerms t, bool back) {
  vec3 terms[5] = vec3[5](t.emission, t.ambient, t.diffuse, t.specular, t.transmitted);
  for (int i = 0; i < 5; ++i) {
    if (back) out_back_terms[i] = terms[i];
    else out_front_terms[i] = terms[i];
  }
}
#else
vec3 all_but_specular(LightingTerms t) {
  t.specular = vec3(0.0);
  return total(t);
}
#endif

void main() {
  // The params map read at the vertex; the base colour is applied per fragment.
  Material m = vertex_material(material, in_uv);
  begin_skinning();
  const vec3 position = instance_point(in_position), raw_normal = instance_normal(in_normal);
  vec3 N = normalize(raw_normal);  // the loader guarantees a usable vertex normal
  LightingTerms front = shade(m, position, N, frame.eye, in_color.rgb);
  // A back face is only drawn for double-sided materials, lit with the flipped normal.
  LightingTerms back = (kUber || kDoubleSided) && m.flags.z != 0u ? shade(m, position, -N, frame.eye, in_color.rgb) : front;
#ifdef VKPHONG_AOV
  write_terms(front, false);
  write_terms(back, true);
  out_normal_depth = vec4(N, view_depth(position));
#else
  out_front_rest = all_but_specular(front);
  out_back_rest = all_but_specular(back);
  out_front_specular = front.specular;
  out_back_specular = back.specular;
  // Unlit: the base colour is the emission (the texel multiplies it).
  const bool unlit = m.flags.y == kShadeUnlit;
  out_front_textured = unlit ? front.emission : front.ambient + front.diffuse;
  out_back_textured = unlit ? back.emission : back.ambient + back.diffuse;
#endif
  out_uv = in_uv;
  out_position_alpha = vec4(position, in_color.a);
  out_raw_normal = raw_normal;
  out_color = in_color.rgb;
  gl_Position = frame.view_proj * vec4(position, 1.0);
}
