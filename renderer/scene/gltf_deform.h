// A primitive's vertices deformed on the host, in double precision, before
// they are placed in the Scene: morph targets (POSITION, NORMAL and TANGENT
// deltas times their weights, sparse accessors included) then skinning
// (glTF 2.0 "Skins": sum over JOINTS_n/WEIGHTS_n sets of w * jointMatrix,
// weights normalised to sum 1; normals by the cofactor (inverse transpose),
// tangents by the matrix itself). The CPU reference and every shading model
// draw the result, so they agree by construction.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace vkphong {

struct VertexArrays {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;   // empty: the file has none
  std::vector<glm::dvec4> tangents;  // empty: not read
};

// What deforms one mesh instance: its node's weights, its skin's joint matrices.
struct MeshDeform {
  const std::vector<double>* weights = nullptr;        // none or empty: zero
  const std::vector<glm::dmat4>* joints = nullptr;     // none: not skinned
  uint32_t joint_base = 0;                             // joints[0]'s index in Scene::joint_matrices
};

// Adds sum_k weights[k] * targets[k]'s deltas. Targets beyond weights.size() weigh 0.
void apply_morph_targets(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::vector<double>& weights,
                         VertexArrays& v, const std::string& at);

// Places the vertices by the skin; returns how many vertices had no usable
// weights (zero or non-finite sum): those stay where their bind position puts
// them. An Error when a joint index with a non-zero weight is past the skin's joints.
size_t apply_skin(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::vector<glm::dmat4>& joints,
                  VertexArrays& v, const std::string& at);

}  // namespace vkphong
