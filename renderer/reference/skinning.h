// The CPU reference's skinning, in double precision and apart from the
// loader's host pose (scene/gltf_deform.h) and the GPU's vertex stages
// (shaders/skinning.glsl): from a Primitive's SkinBinding (bind pose, joints,
// normalised weights) and the Scene's joint matrices, each vertex placed by
// M = sum_i w_i J_i, its normal by inverse(transpose(M)) (renormalised; the
// side kept by det's sign where M is singular, as the GPU's cofactor does),
// its tangent's direction by M. Tests compare the GPU's images against it.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong::reference {

struct SkinnedVertices {
  std::vector<glm::dvec3> positions, normals;  // world space; normals unit (or zero where M collapses them)
  std::vector<glm::dvec4> tangents;            // xyz unit, w the handedness; empty without tangents
};

// p's vertices as its skin places them; p must be skinned (p.skin).
SkinnedVertices skin_vertices(const Scene& scene, const Primitive& p);

// The blended joint matrix of vertex i of a skinned primitive.
glm::dmat4 vertex_skin_matrix(const Scene& scene, const SkinBinding& skin, size_t i);

// `scene` with each skinned primitive's positions, normals and tangents
// replaced by skin_vertices' (what the GPU draws), for the reference's lighting.
Scene with_reference_skinning(const Scene& scene);

}  // namespace vkphong::reference
