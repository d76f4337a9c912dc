// Phong's fragment stage (phong.frag; phong_flat.frag reads the per-draw values
// from flat varyings, flat_constants.glsl; phong_lean.frag only position and
// normal, phong_vertex.glsl): the interpolated normal,
// renormalised (and normal-mapped), and the model per fragment with the
// material's maps applied. phong_tiled.frag and phong_tiled_lean.frag add the
// per-tile light lists (VKPHONG_TILED_LIGHTS, tiled_lights.glsl).
#include "bindings.glsl"
#ifdef VKPHONG_FLAT_CONSTANTS_IN
#include "flat_constants.glsl"  // frame, the material and the first lights from flat inputs
#else
#include "baked_constants.glsl"  // or, in a pipeline made for one material, from specialization constants
#endif
#include "lighting.glsl"
#include "texturing.glsl"
#include "outputs.glsl"
#include "face_normal.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
#ifdef VKPHONG_LEAN_VARYINGS  // phong_lean.vert's two outputs (phong_vertex.glsl)
const vec4 in_color = vec4(1.0), in_uv = vec4(0.0), in_tangent = vec4(0.0);
#else
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;
layout(location = 4) in vec4 in_tangent;
#endif

void main() {
  // First: derivatives need uniform control flow, before any discard (MASK).
  vec3 face = face_normal_from_derivatives(in_position);
  read_draw_constants();
  Material m = draw_material();
  TexCoord c = tex_coord(in_uv);
  vec4 texel = base_texel(m, c);
  vec4 color = kVertexColors ? in_color : vec4(1.0);  // white when no primitive has COLOR_0
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * color.a);
  // The face normal only where the interpolated one cannot be normalised.
  vec3 N = in_normal;
  if (!kNormalFallback || normalisable(N)) N /= length(N);
  else N = normalize(face);
  N = mapped_normal(m, c, N, in_tangent);
  if (!gl_FrontFacing) N = -N;  // only double-sided materials draw back faces
  LightingTerms t = shade(textured_material(m, c, texel), in_position, N, frame.eye, color.rgb);
  float depth = view_depth(in_position);
  write_outputs(total(t), t.emission, t.ambient, t.diffuse, t.specular, t.transmitted, N, depth);
}
