// The vertex stage of the models that light their vertices: Gouraud's
// (gouraud.vert; gouraud_lean.vert defines VKPHONG_LEAN_VARYINGS: see
// phong_vertex.glsl), the model at each vertex with its normal, the colours
// interpolated; and flat's (flat.vert, VKPHONG_FLAT_SHADING), the model at the
// centroid of the triangle the vertex provokes, with its face normal, its
// colours flat (the stream: FlatVertex, scene/provoking_layout.h).
#include "bindings.glsl"
#include "baked_constants.glsl"  // in a pipeline made for one material, the values from specialization constants
#include "opaque_uniforms.glsl"
// Without baked constants the lights' values are hidden from lavapipe's
// uniform inlining (opaque_uniforms.glsl); the baked ones stay constants.
Light vertex_light_at(uint i) { return kBakedConstants ? baked_light_at(i) : opaque_light(baked_light_at(i)); }
#undef light_at
#define light_at vertex_light_at
#include "lighting.glsl"
#include "instancing.glsl"
#include "maps.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
#ifdef VKPHONG_FLAT_SHADING
layout(location = 4) in vec3 in_centroid;
#endif
#ifdef VKPHONG_LEAN_VARYINGS  // single-sided, untextured, white: the front colour is all
const vec4 in_color = vec4(1.0);
const vec4 in_uv = vec4(0.0);
#else
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;  // TEXCOORD_0, TEXCOORD_1
#endif
#define VKPHONG_VERTEX_LIT_VARYING out
#include "vertex_lit_interface.glsl"

#ifdef VKPHONG_AOV
void write_terms(LightingTerms t, bool back) {
  vec3 terms[5] = vec3[5](t.emission, t.ambient, t.diffuse, t.specular, t.transmitted);
  for (int i = 0; i < 5; ++i) {
    if (back) vl_back_terms[i] = terms[i];
    else vl_front_terms[i] = terms[i];
  }
}
#endif

void main() {
  read_draw_constants();
  begin_opaque_uniforms();
  if (!kBakedConstants) g_baked_frame = opaque_frame(g_baked_frame);
  // The params map read at the vertex; the base colour is applied per fragment.
  Material m = vertex_material(kBakedConstants ? draw_material() : opaque_material(draw_material()), in_uv);
  begin_skinning();
  const vec3 position = instance_point(in_position);
#ifdef VKPHONG_FLAT_SHADING
  // A unit face normal already, unless an instance scales it; skinned: the skinned triangle's.
  vec3 center = in_centroid, face = in_normal;
  if (kSkinning) skinned_face(uint(gl_VertexIndex), in_normal, center, face);
  const vec3 lit_point = instance_placed_point(center);
  const vec3 N = kInstancing ? normalize(instance_placed_normal(face)) : face;
#else
  const vec3 lit_point = position;
  vec3 N = normalize(instance_normal(in_normal));  // the loader guarantees a usable vertex normal
#endif
  LightingTerms front = shade(m, lit_point, N, frame.eye, in_color.rgb);
  // A back face is only drawn for double-sided materials, lit with the flipped normal.
  LightingTerms back = (kUber || kDoubleSided) && m.flags.z != 0u ? shade(m, lit_point, -N, frame.eye, in_color.rgb) : front;
  vl_front = total(front);
#ifndef VKPHONG_LEAN_VARYINGS
  vl_back = total(back);
  vl_front_textured = front.tinted;
  vl_back_textured = back.tinted;
  vl_uv = in_uv;
  vl_alpha = in_color.a;
  vl_front_ambient = kOcclusionMaps || kUber ? front.ambient : vec3(0.0);
  vl_back_ambient = kOcclusionMaps || kUber ? back.ambient : vec3(0.0);
#endif
#ifdef VKPHONG_AOV
  write_terms(front, false);
  write_terms(back, true);
  vl_normal = N;
  vl_depth = view_depth(position);
#endif
  gl_Position = frame.view_proj * vec4(position, 1.0);
  write_point_size();
}
