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

// Whether some triangle's vertex normals can interpolate to a normal that does
// not normalise (the shaders' face-normal fallback). A fragment whose pixel
// centre the triangle covers gets n = sum w_i n_i with w_i >= 0, sum 1: a point
// of the triangle with corners n_0, n_1, n_2, so |n| is at least that
// triangle's distance from the origin. Not when that distance is at least
// kMinInterpolatedNormal for every triangle (and every normal is finite): far
// above the shaders' 1e-20 and fp32's interpolation error (~1e-7 |n_i|).
inline constexpr double kMinInterpolatedNormal = 1e-3;
bool can_interpolate_to_zero(const Primitive& p);

// The distance from the origin to the triangle (a, b, c), edges and inside included.
double distance_to_origin(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Fills p.tangents from texture coordinate set `set` (for a normal map
// without TANGENT): per vertex, the sum of its triangles' dP/du made
// orthogonal to the vertex normal, and the handedness w that makes glTF's
// bitangent cross(N, T) * w point along -dP/dv (up the image). A vertex
// without uv area around it gets a zero tangent (its normal is not mapped).
void generate_vertex_tangents(Primitive& p, int set);

}  // namespace vkphong
