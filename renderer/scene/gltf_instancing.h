// EXT_mesh_gpu_instancing: a node's per-instance TRANSLATION, ROTATION and
// SCALE accessors as one TRS matrix per instance (docs/scene-format.md,
// "Geometry and camera"). The node's world transform applies after them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace vkphong {

inline constexpr const char* kGpuInstancing = "EXT_mesh_gpu_instancing";

// The instances' T x R x S, in instance order; nullopt when the node has no
// EXT_mesh_gpu_instancing object. An accessor of the wrong type, counts that
// differ, a non-finite value or a zero quaternion is an error naming it
// (`where` is the node, "nodes[3]"); no attribute at all, or a count of 0, is
// an error too (the spec requires one attribute; an empty field draws nothing
// and says so rather than drawing one).
std::optional<std::vector<glm::dmat4>> read_gpu_instances(const tinygltf::Model& model, const tinygltf::Node& node,
                                                          const std::string& where);

}  // namespace vkphong
