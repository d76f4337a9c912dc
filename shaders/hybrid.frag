#version 450
// Hybrid shading, per fragment: Gouraud's interpolated terms (as gouraud.frag),
// except the specular on the sides hybrid.geom flagged, which is Phong's:
// shade() on the interpolated position and renormalised normal, exactly as
// phong.frag runs it; only its specular is used, so the compiler drops the rest.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "texturing.glsl"
#include "outputs.glsl"

#ifdef VKPHONG_AOV
layout(location = 0) in vec3 in_front_terms[5];
layout(location = 5) in vec3 in_back_terms[5];
layout(location = 10) in vec4 in_normal_depth;
#else
layout(location = 0) in vec3 in_front_rest;
layout(location = 1) in vec3 in_back_rest;
layout(location = 2) in vec3 in_front_specular;
layout(location = 3) in vec3 in_back_specular;
layout(location = 4) in vec3 in_front_textured;
layout(location = 5) in vec3 in_back_textured;
#endif
layout(location = 11) in vec4 in_uv;
layout(location = 12) in vec4 in_position_alpha;
layout(location = 13) in vec3 in_raw_normal;
layout(location = 14) flat in uint in_flags;
layout(location = 15) in vec3 in_color;  // COLOR_0's rgb

void main() {
  Material m = material;
  TexCoord c = tex_coord(in_uv);
  vec4 texel = base_texel(m, c);
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * in_position_alpha.w);
  vec3 emissive = emissive_texel(m, c);
  const bool front = gl_FrontFacing;
#ifdef VKPHONG_AOV
  vec3 t[5];
  for (int i = 0; i < 5; ++i) t[i] = front ? in_front_terms[i] : in_back_terms[i];
  vec3 specular = t[3];
#else
  vec3 specular = front ? in_front_specular : in_back_specular;
#endif
  // Uniform over the triangle, so llvmpipe (which shades each triangle's 4x4
  // blocks separately) skips it on unflagged triangles: measured in
  // docs/shading-hybrid.md.
  if ((in_flags & (front ? 1u : 2u)) != 0u) {
    vec3 N = in_raw_normal;  // as phong.frag
    if (!kNormalFallback || normalisable(N)) N /= length(N);
    else N = face_normal(gl_PrimitiveID);
    if (!front) N = -N;  // only double-sided materials draw back faces
    // The material with its maps at this fragment (ks, n per texel), as phong.frag.
    specular = shade(textured_material(m, c, texel), in_position_alpha.xyz, N, frame.eye, in_color).specular;
  }
  // The vertices shaded with the untextured colour; the texel scales the
  // ambient and diffuse part per fragment, as in gouraud.frag.
  // The emissive texel multiplies the emission per fragment.
#ifdef VKPHONG_AOV
  t[0] *= emissive;
  t[1] *= texel.rgb;
  t[2] *= texel.rgb;
  t[3] = specular;
  vec3 beauty = t[0] + t[1] + t[2] + t[3] + t[4];
  vec3 N = normalize(front ? in_normal_depth.xyz : -in_normal_depth.xyz);
  write_outputs(beauty, t[0], t[1], t[2], t[3], t[4], N, in_normal_depth.w);
#else
  vec3 rest = front ? in_front_rest : in_back_rest;
  if (has_texture(m)) rest += (texel.rgb - 1.0) * (front ? in_front_textured : in_back_textured);
  if (has_map(m, kMapEmissive)) rest += (emissive - 1.0) * finite_non_negative(m.emission.rgb);
  write_outputs(rest + specular, vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), 0.0);
#endif
}
