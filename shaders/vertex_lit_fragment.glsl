// The fragment stage of the models that light their vertices (flat and
// gouraud): the colour lit per vertex, scaled per fragment by the base, emissive
// and occlusion texels. flat.frag defines VKPHONG_FLAT_SHADING: its inputs are
// flat (one value per triangle, from flat.vert) and its texel constant;
// gouraud.frag interpolates them. Everything else is one code.
#ifdef VKPHONG_FLAT_SHADING
#define VKPHONG_VERTEX_LIT_IN flat in
#else
#define VKPHONG_VERTEX_LIT_IN in
#endif
#include "bindings.glsl"
#include "specialization.glsl"
#include "texturing.glsl"
#include "outputs.glsl"

layout(location = 0) VKPHONG_VERTEX_LIT_IN vec3 in_front;
#ifdef VKPHONG_LEAN_VARYINGS  // gouraud_lean.vert's and flat_lean.vert's one output
#define in_back in_front
const vec3 in_front_textured = vec3(0.0), in_back_textured = vec3(0.0);
const vec4 in_uv = vec4(0.0);
const float in_alpha = 1.0;
const vec3 in_front_ambient = vec3(0.0), in_back_ambient = vec3(0.0);
#else
layout(location = 1) VKPHONG_VERTEX_LIT_IN vec3 in_back;
layout(location = 14) VKPHONG_VERTEX_LIT_IN vec3 in_front_textured;
layout(location = 15) VKPHONG_VERTEX_LIT_IN vec3 in_back_textured;
layout(location = 16) VKPHONG_VERTEX_LIT_IN vec4 in_uv;
layout(location = 17) VKPHONG_VERTEX_LIT_IN float in_alpha;
layout(location = 18) VKPHONG_VERTEX_LIT_IN vec3 in_front_ambient;
layout(location = 19) VKPHONG_VERTEX_LIT_IN vec3 in_back_ambient;
#endif
#ifdef VKPHONG_AOV
layout(location = 2) VKPHONG_VERTEX_LIT_IN vec3 in_front_terms[5];
layout(location = 7) VKPHONG_VERTEX_LIT_IN vec3 in_back_terms[5];
layout(location = 12) VKPHONG_VERTEX_LIT_IN vec3 in_normal;
layout(location = 13) in float in_depth;  // per fragment in both
#endif

void main() {
  Material m = material;
#ifdef VKPHONG_FLAT_SHADING
  // One texel per triangle, at the centroid's coordinates, from the base
  // level (constant coordinates have no footprint to filter).
  TexCoord c = constant_tex_coord(in_uv);
#else
  TexCoord c = tex_coord(in_uv);
#endif
  vec4 texel = base_texel(m, c);
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * in_alpha);
  // The vertices shaded with the untextured colour; the texel scales the
  // ambient and diffuse part per fragment (nothing added without a texture).
  vec3 beauty = gl_FrontFacing ? in_front : in_back;
  if (has_texture(m)) beauty += (texel.rgb - 1.0) * (gl_FrontFacing ? in_front_textured : in_back_textured);
  // Emission x the emissive texel; the ambient x the occlusion factor (after the base texel).
  vec3 emissive = emissive_texel(m, c);
  float occlusion = occlusion_factor(m, c);
  if (has_map(m, kMapEmissive)) beauty += (emissive - 1.0) * finite_non_negative(m.emission.rgb);
  if (has_map(m, kMapOcclusion)) beauty += (occlusion - 1.0) * texel.rgb * (gl_FrontFacing ? in_front_ambient : in_back_ambient);
#ifdef VKPHONG_AOV
  vec3 t[5];
  for (int i = 0; i < 5; ++i) t[i] = gl_FrontFacing ? in_front_terms[i] : in_back_terms[i];
  t[0] *= emissive;
  t[1] *= texel.rgb * occlusion;
  t[2] *= texel.rgb;
#ifdef VKPHONG_FLAT_SHADING
  vec3 N = gl_FrontFacing ? in_normal : -in_normal;  // the face normal, unit already
#else
  vec3 N = normalize(gl_FrontFacing ? in_normal : -in_normal);
#endif
  write_outputs(beauty, t[0], t[1], t[2], t[3], t[4], N, in_depth);
#else
  write_outputs(beauty, vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), 0.0);
#endif
}
