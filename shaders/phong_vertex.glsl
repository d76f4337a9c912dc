// Phong's vertex stage (phong.vert, and phong_flat.vert, which also hands the
// per-draw values on as flat varyings: flat_constants.glsl): pass the
// world-space position and normal on; the model runs per fragment. Also the
// vertex stage of flat, fast-phong and the reduced-normals G-buffer.
#include "bindings.glsl"
#include "instancing.glsl"
#ifdef VKPHONG_FLAT_CONSTANTS_OUT
#include "flat_constants.glsl"
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
// VKPHONG_LEAN_VARYINGS (phong_lean.vert, gouraud_lean.vert; renderer/shading
// picks them for untextured scenes without COLOR_0 or AOVs): the other inputs
// and outputs are not declared at all. lavapipe fetches every declared input
// and stores every declared output in every vertex, used or not (measured in
// docs/peers.md).
#ifndef VKPHONG_LEAN_VARYINGS
layout(location = 2) in vec4 in_color;
layout(location = 3) in vec4 in_uv;       // TEXCOORD_0, TEXCOORD_1
layout(location = 4) in vec4 in_tangent;  // normal maps only
layout(location = 2) out vec4 out_color;
layout(location = 3) out vec4 out_uv;
layout(location = 4) out vec4 out_tangent;
#endif

void main() {
  begin_skinning();
  const vec3 position = instance_point(in_position);
  out_position = position;
  out_normal = instance_normal(in_normal);
#ifndef VKPHONG_LEAN_VARYINGS
  out_color = in_color;
  out_uv = in_uv;
  out_tangent = instance_tangent(in_tangent);
#endif
#ifdef VKPHONG_FLAT_CONSTANTS_OUT
  write_flat_constants();
#endif
  gl_Position = frame.view_proj * vec4(position, 1.0);
  write_point_size();
}
