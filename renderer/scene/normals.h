// Normals the lighting model can use: generated where the file has none
// (N_V = sum N_k / |sum N_k| over the faces around a position), repaired where
// the file's are unusable (zero length, NaN), and the geometric face normal.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// The unit normal of triangle t, on its counter-clockwise side. A degenerate
// triangle (zero area) gets the mean of its vertex normals, or +Z.
glm::vec3 triangle_normal(const Primitive& p, size_t t);

// Fills p.normals with the normalised sum of the unit face normals of all
// triangles that touch a vertex at the same position (so seams stay smooth).
void generate_vertex_normals(Primitive& p);

// Replaces each unusable file normal (zero, NaN, Inf) by the generated one,
// and normalises the rest. Returns how many were replaced.
size_t repair_vertex_normals(Primitive& p);

// Fills p.tangents from texture coordinate set `set` (for a normal map
// without TANGENT): per vertex, the sum of its triangles' dP/du made
// orthogonal to the vertex normal, and the handedness w that makes glTF's
// bitangent cross(N, T) * w point along -dP/dv (up the image). A vertex
// without uv area around it gets a zero tangent (its normal is not mapped).
void generate_vertex_tangents(Primitive& p, int set);

}  // namespace vkphong
