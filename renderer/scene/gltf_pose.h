// A glTF file's node hierarchy as a Pose: the rest pose the file states, the
// world transforms a pose gives every node, and its skins' joint matrices.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/pose.h"

namespace vkphong {

// Each node's translation, rotation (normalised), scale or matrix, and its
// weights (the node's, else its mesh's). A matrix that is not 16 numbers or a
// zero quaternion is an Error naming the node.
Pose rest_pose(const tinygltf::Model& model);

// Every node's world transform under `pose`: its parent's (the first that
// lists it as a child) times its local one; roots are placed by the identity.
std::vector<glm::dmat4> node_world_transforms(const tinygltf::Model& model, const Pose& pose);

// skins[skin]'s joint matrices (glTF 2.0 "Skins"): world(joints[i]) *
// inverseBindMatrices[i] (identity without the accessor). They place skinned
// vertices in world space; the skinned mesh node's own transform is not applied.
// A missing joint, too few or non-finite inverse bind matrices: an Error naming the skin.
std::vector<glm::dmat4> joint_matrices(const tinygltf::Model& model, int skin, const std::vector<glm::dmat4>& worlds);

}  // namespace vkphong
