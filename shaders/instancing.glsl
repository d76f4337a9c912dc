// The vertex stages' placement of a vertex (EXT_mesh_gpu_instancing, and the
// point size of point lists). Without kInstancing every vertex is already in
// world space and these return their argument (the branch folds away); with
// it, the draw's instances are entries firstInstance.. of the instance buffer
// (gpu_types.h Instance), and a primitive without instances points at the
// identity entry 0.
#ifndef VKPHONG_INSTANCING_GLSL
#define VKPHONG_INSTANCING_GLSL
#include "gpu_types.h"
#include "specialization.glsl"
#include "skinning.glsl"

layout(set = 0, binding = kBindingInstances, std430) readonly buffer InstanceBlock { Instance instances[]; };

vec3 instance_placed_point(vec3 p) {
  if (!kInstancing) return p;
  return (instances[gl_InstanceIndex].model * vec4(p, 1.0)).xyz;
}
// Unnormalised: every reader normalises (or renormalises per fragment).
vec3 instance_placed_normal(vec3 n) {
  if (!kInstancing) return n;
  return mat3(instances[gl_InstanceIndex].normal) * n;
}
// (instance_placed_*: the instance's placement alone.)
// A tangent's direction moves with the surface (w, the handedness, is the
// loader's: one Primitive's instances share their handedness).
vec4 instance_tangent(vec4 t) {
  t = skin_tangent(t);
  if (!kInstancing) return t;
  return vec4(mat3(instances[gl_InstanceIndex].model) * t.xyz, t.w);
}
// A skinned vertex is skinned first, then placed (skinning.glsl; begin_skinning() has run).
vec3 instance_point(vec3 p) { return instance_placed_point(skin_point(p)); }
vec3 instance_normal(vec3 n) { return instance_placed_normal(skin_normal(n)); }
// Points are one pixel (docs/scene-format.md); other topologies ignore it.
void write_point_size() {
  if (kPoints) gl_PointSize = 1.0;
}
#endif
