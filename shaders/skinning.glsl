// Skinning on the GPU (glTF 2.0 "Skins"): a vertex is placed by the weighted
// sum of its joints' matrices, M = sum w_i J_i (weights normalised by the
// loader), its normal by M's cofactor matrix with det's sign (the inverse
// transpose times |det|: exact for the blended matrix, defined where M is
// singular), its tangent by M itself. Without kSkinning (no drawn primitive is
// skinned) every function returns its argument and the reads fold away.
// Also the CPU reference's convention (renderer/reference/skinning.h).
#ifndef VKPHONG_SKINNING_GLSL
#define VKPHONG_SKINNING_GLSL
#include "gpu_types.h"
#include "specialization.glsl"

layout(set = 0, binding = kBindingJoints, std430) readonly buffer JointBlock { mat4 joint_matrices[]; };
#ifdef VKPHONG_FLAT_SHADING  // flat's vertices are the flat stream's
layout(set = 0, binding = kBindingFlatSkinVertices, std430) readonly buffer SkinVertexBlock { SkinVertex skin_vertices[]; };
#else
layout(set = 0, binding = kBindingSkinVertices, std430) readonly buffer SkinVertexBlock { SkinVertex skin_vertices[]; };
#endif

// The vertex's blended joint matrix, set once by begin_skinning().
mat4 vertex_skin = mat4(1.0);

mat4 skin_matrix(uint v) {
  const SkinVertex s = skin_vertices[v];
  mat4 m = s.weights[0].x * joint_matrices[s.joints[0].x] + s.weights[0].y * joint_matrices[s.joints[0].y] +
           s.weights[0].z * joint_matrices[s.joints[0].z] + s.weights[0].w * joint_matrices[s.joints[0].w];
  if (s.weights[1] != vec4(0.0))  // most vertices have at most four joints
    m += s.weights[1].x * joint_matrices[s.joints[1].x] + s.weights[1].y * joint_matrices[s.joints[1].y] +
         s.weights[1].z * joint_matrices[s.joints[1].z] + s.weights[1].w * joint_matrices[s.joints[1].w];
  return m;
}

// First in every vertex stage's main().
void begin_skinning() {
  if (kSkinning) vertex_skin = skin_matrix(uint(gl_VertexIndex));
}

vec3 skin_point(vec3 p) { return kSkinning ? (vertex_skin * vec4(p, 1.0)).xyz : p; }
// Unnormalised, as instance_normal().
vec3 skin_normal(vec3 n) {
  if (!kSkinning) return n;
  const mat3 a = mat3(vertex_skin);
  const mat3 cofactor = mat3(cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1]));
  return (determinant(a) < 0.0 ? -1.0 : 1.0) * (cofactor * n);
}
vec4 skin_tangent(vec4 t) { return kSkinning ? vec4(mat3(vertex_skin) * t.xyz, t.w) : t; }

// Flat: the triangle vertex v lights, skinned: its centroid (`center`) and its unit face
// normal (counter-clockwise side; a degenerate one keeps `fallback`).
void skinned_face(uint v, vec3 fallback, out vec3 center, out vec3 normal) {
  const uvec4 c = skin_vertices[v].corners;
  vec3 p[3];
  for (int i = 0; i < 3; ++i) p[i] = (skin_matrix(c[i]) * vec4(skin_vertices[c[i]].position.xyz, 1.0)).xyz;
  center = (p[0] + p[1] + p[2]) / 3.0;
  const vec3 n = cross(p[1] - p[0], p[2] - p[0]);
  normal = dot(n, n) > 0.0 ? normalize(n) : fallback;
}
#endif
