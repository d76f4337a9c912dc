#include "scene/gltf_pose.h"

#include <cmath>

#include "scene/gltf_accessors.h"
#include "util/error.h"

namespace vkphong {
namespace {

NodePose node_rest_pose(const tinygltf::Model& model, const tinygltf::Node& node, const std::string& where) {
  NodePose p;
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[size_t(i)];  // column-major, as glTF
    p.matrix = m;
  } else if (!node.matrix.empty()) {
    fail(ErrorKind::Input, where + ".matrix: expected 16 numbers");
  }
  if (node.translation.size() == 3) p.translation = glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
  if (node.rotation.size() == 4) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF: x, y, z, w
    const double len = glm::length(q);
    if (!(len > 0.0)) fail(ErrorKind::Input, where + ".rotation: zero quaternion");
    p.rotation = q / len;
  }
  if (node.scale.size() == 3) p.scale = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
  p.weights = node.weights;
  if (p.weights.empty() && node.mesh >= 0 && size_t(node.mesh) < model.meshes.size())
    p.weights = model.meshes[size_t(node.mesh)].weights;
  return p;
}

}  // namespace

Pose rest_pose(const tinygltf::Model& model) {
  Pose pose;
  pose.nodes.reserve(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i)
    pose.nodes.push_back(node_rest_pose(model, model.nodes[i], "nodes[" + std::to_string(i) + "]"));
  return pose;
}

std::vector<glm::dmat4> node_world_transforms(const tinygltf::Model& model, const Pose& pose) {
  const size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (int c : model.nodes[i].children)
      if (c >= 0 && size_t(c) < n && parent[size_t(c)] < 0 && size_t(c) != i) parent[size_t(c)] = int(i);
  std::vector<glm::dmat4> world(n, glm::dmat4(1.0));
  std::vector<char> done(n, 0);
  std::vector<size_t> chain;
  for (size_t i = 0; i < n; ++i) {
    // Up to the first placed ancestor (or a root), then down again; a cycle
    // (refused elsewhere for the drawn scene) ends the walk as a root would.
    chain.clear();
    for (size_t k = i; !done[k]; k = size_t(parent[k])) {
      done[k] = 2;  // on the chain
      chain.push_back(k);
      if (parent[k] < 0 || done[size_t(parent[k])] == 2) break;
    }
    for (size_t j = chain.size(); j-- > 0;) {
      const size_t k = chain[j];
      const bool placed_parent = parent[k] >= 0 && done[size_t(parent[k])] == 1;
      world[k] = (placed_parent ? world[size_t(parent[k])] : glm::dmat4(1.0)) * pose.nodes[k].local();
      done[k] = 1;
    }
  }
  return world;
}

std::vector<glm::dmat4> joint_matrices(const tinygltf::Model& model, int skin, const std::vector<glm::dmat4>& worlds) {
  const std::string where = "skins[" + std::to_string(skin) + "]";
  if (skin < 0 || size_t(skin) >= model.skins.size()) fail(ErrorKind::Input, where + " does not exist");
  const tinygltf::Skin& s = model.skins[size_t(skin)];
  std::vector<float> ibm;
  if (s.inverseBindMatrices >= 0) {
    ibm = read_float_accessor(model, s.inverseBindMatrices, 16);
    if (ibm.size() < 16 * s.joints.size())
      fail(ErrorKind::Input, where + ".inverseBindMatrices: " + std::to_string(ibm.size() / 16) + " matrices for " +
                                 std::to_string(s.joints.size()) + " joints");
  }
  std::vector<glm::dmat4> out(s.joints.size(), glm::dmat4(1.0));
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const int joint = s.joints[j];
    if (joint < 0 || size_t(joint) >= worlds.size())
      fail(ErrorKind::Input, where + ".joints[" + std::to_string(j) + "]: nodes[" + std::to_string(joint) + "] does not exist");
    glm::dmat4 inverse_bind(1.0);
    for (int i = 0; i < 16 && !ibm.empty(); ++i) {
      const float v = ibm[16 * j + size_t(i)];
      if (!std::isfinite(v))
        fail(ErrorKind::Input, where + ".inverseBindMatrices: matrix " + std::to_string(j) + " is not finite");
      inverse_bind[i / 4][i % 4] = v;
    }
    out[j] = worlds[size_t(joint)] * inverse_bind;
  }
  return out;
}

}  // namespace vkphong
