// The fragment stage of the models that light their vertices (flat and
// gouraud): the colour lit per vertex, scaled per fragment by the base, emissive
// and occlusion texels. flat.frag defines VKPHONG_FLAT_SHADING: its inputs are
// flat (one value per triangle, from flat.vert) and its texel constant;
// gouraud.frag interpolates them. Everything else is one code.
// In a pipeline made for one material the material's lighting fields (opacity,
// cutoff, emission) come from specialization constants, as in the vertex stage
// and Phong's fragment stage: reading them from the uniform block made flat's
// and Gouraud's fragment stage 5-7x slower than Phong's on a textured cube
// (Cube-textransform at 320x240: flat 0.81 -> 0.16 ms, Gouraud 1.9 -> 0.22 ms).
#include "bindings.glsl"
#include "specialization.glsl"
#include "baked_constants.glsl"  // in a pipeline made for one material, its lighting fields from specialization constants
#include "texturing.glsl"
#include "outputs.glsl"

#define VKPHONG_VERTEX_LIT_VARYING in
#include "vertex_lit_interface.glsl"
#ifdef VKPHONG_LEAN_VARYINGS  // gouraud_lean.vert's and flat_lean.vert's one output
#define vl_back vl_front
const vec3 vl_front_textured = vec3(0.0), vl_back_textured = vec3(0.0);
const vec4 vl_uv = vec4(0.0);
const float vl_alpha = 1.0;
const vec3 vl_front_ambient = vec3(0.0), vl_back_ambient = vec3(0.0);
#endif

void main() {
  read_draw_constants();
  Material m = draw_material();
#ifdef VKPHONG_FLAT_SHADING
  // One texel per triangle, at the centroid's coordinates, from the base
  // level (constant coordinates have no footprint to filter).
  TexCoord c = constant_tex_coord(vl_uv);
#else
  TexCoord c = tex_coord(vl_uv);
#endif
  vec4 texel = base_texel(m, c);
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * vl_alpha);
  // The vertices shaded with the untextured colour; the texel scales the
  // ambient and diffuse part per fragment (nothing added without a texture).
  vec3 beauty = gl_FrontFacing ? vl_front : vl_back;
  if (has_texture(m)) beauty += (texel.rgb - 1.0) * (gl_FrontFacing ? vl_front_textured : vl_back_textured);
  // Emission x the emissive texel; the ambient x the occlusion factor (after the base texel).
  vec3 emissive = emissive_texel(m, c);
  float occlusion = occlusion_factor(m, c);
  if (has_map(m, kMapEmissive)) beauty += (emissive - 1.0) * finite_non_negative(m.emission.rgb);
  if (has_map(m, kMapOcclusion)) beauty += (occlusion - 1.0) * texel.rgb * (gl_FrontFacing ? vl_front_ambient : vl_back_ambient);
#ifdef VKPHONG_AOV
  vec3 t[5];
  for (int i = 0; i < 5; ++i) t[i] = gl_FrontFacing ? vl_front_terms[i] : vl_back_terms[i];
  t[0] *= emissive;
  t[1] *= texel.rgb * occlusion;
  t[2] *= texel.rgb;
#ifdef VKPHONG_FLAT_SHADING
  vec3 N = gl_FrontFacing ? vl_normal : -vl_normal;  // the face normal, unit already
#else
  vec3 N = normalize(gl_FrontFacing ? vl_normal : -vl_normal);
#endif
  write_outputs(beauty, t[0], t[1], t[2], t[3], t[4], N, vl_depth);
#else
  write_outputs(beauty, vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), 0.0);
#endif
}
