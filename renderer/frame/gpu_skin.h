// The host side of skinning on the GPU (shaders/skinning.glsl): each vertex
// stream's SkinVertex entries and the joint matrices, from a Scene's
// SkinBinding and joint_matrices. Only a scene with a skinned primitive has them.
#pragma once

#include <vector>

#include "scene/scene.h"
#include "shaders/gpu_types.h"

namespace vkphong {

// Whether any primitive of `scene` is skinned (then every vertex of both
// streams gets a SkinVertex; an unskinned one, the identity's joint 0).
bool has_skinned_primitive(const Scene& scene);

// Vertex i of a skinned primitive (`corners`: flat's triangle, stream indices).
gpu::SkinVertex skin_vertex(const SkinBinding& skin, uint32_t i, const glm::uvec4& corners = glm::uvec4(0u));
// A vertex that no joint moves, at `position` (already in world space).
gpu::SkinVertex unskinned_vertex(const glm::vec3& position, const glm::uvec4& corners = glm::uvec4(0u));

// The joint buffer's contents: scene.joint_matrices in float, or the identity alone.
std::vector<glm::mat4> gpu_joint_matrices(const Scene& scene);

}  // namespace vkphong
