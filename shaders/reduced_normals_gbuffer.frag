#version 450
// reduced-normals, pass 1: the G-buffer. Everything Phong's fragment shader
// would hand to shade() is stored instead of lit, bit for bit the same inputs
// (same vertex shader, phong.vert, so the same rasterisation and varyings), so
// the compute pass (reduced_normals_*.comp) reproduces Phong exactly where it
// lights a pixel. Layout: docs/shading-reduced-normals.md.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"  // normalisable; shade() itself is not called here
#include "texturing.glsl"
#include "face_normal.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;  // TEXCOORD_0, TEXCOORD_1 (only the base colour map is read here)

layout(location = 0) out vec4 g_position;  // xyz: world position; w: material index
layout(location = 1) out vec4 g_normal;    // xyz: shaded unit normal (facing-corrected); w: depth along the view axis
layout(location = 2) out vec4 g_color;     // rgb: COLOR_0 x texel; w: surface id + 1 (0 = nothing drawn)

void main() {
  vec3 face = face_normal_from_derivatives(in_position);  // first: uniform control flow, before a discard
  Material m = material;
  vec4 texel = base_texel(m, tex_coord(in_uv));
  fragment_alpha(m, m.diffuse.w * texel.a * in_color.a);  // MASK discards here; only opaque/MASK draws come here
  vec3 N = in_normal;  // as phong.frag
  if (!kNormalFallback || normalisable(N)) N /= length(N);
  else N = normalize(face);
  if (!gl_FrontFacing) N = -N;
  g_position = vec4(in_position, float(draw.material));
  g_normal = vec4(N, view_depth(in_position));
  // The draw's first face-normal index identifies the primitive instance;
  // exact as a float below 2^24 triangles (beyond, ids may merge: the normal
  // and depth tests still guard the interpolation).
  g_color = vec4(in_color.rgb * texel.rgb, float(draw.first_triangle) + 1.0);
}
