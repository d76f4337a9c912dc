#include "reference/skinning.h"

#include <cmath>
#include <stdexcept>

namespace vkphong::reference {

glm::dmat4 vertex_skin_matrix(const Scene& scene, const SkinBinding& skin, size_t i) {
  glm::dmat4 m(0.0);
  for (int set = 0; set < 2; ++set)
    for (int k = 0; k < 4; ++k) {
      const double w = skin.weights[set][i][k];
      if (w == 0.0) continue;
      const size_t joint = skin.joints[set][i][k];
      if (joint >= scene.joint_matrices.size()) throw std::out_of_range("reference skinning: joint past the matrices");
      m += w * scene.joint_matrices[joint];
    }
  return m;
}

SkinnedVertices skin_vertices(const Scene& scene, const Primitive& p) {
  if (!p.skin) throw std::invalid_argument("reference skinning: " + p.name + " is not skinned");
  const SkinBinding& skin = *p.skin;
  SkinnedVertices out;
  for (size_t i = 0; i < skin.positions.size(); ++i) {
    const glm::dmat4 m = vertex_skin_matrix(scene, skin, i);
    out.positions.push_back(glm::dvec3(m * glm::dvec4(glm::dvec3(skin.positions[i]), 1.0)));
    const glm::dmat3 linear(m);
    const double det = glm::determinant(linear);
    glm::dvec3 n(0.0);
    if (i < skin.normals.size()) {
      const glm::dvec3 bind(skin.normals[i]);
      if (std::abs(det) > 1e-300) {
        n = glm::transpose(glm::inverse(linear)) * bind;
      } else {  // singular: the adjugate's transpose (det * inverse transpose), oriented as det's sign says
        const glm::dmat3 adj_t(glm::cross(linear[1], linear[2]), glm::cross(linear[2], linear[0]), glm::cross(linear[0], linear[1]));
        n = (det < 0.0 ? -1.0 : 1.0) * (adj_t * bind);
      }
      const double len = glm::length(n);
      if (len > 0.0) n /= len;
    }
    out.normals.push_back(n);
    if (i < skin.tangents.size()) {
      glm::dvec3 t = linear * glm::dvec3(skin.tangents[i]);
      const double len = glm::length(t);
      if (len > 0.0) t /= len;
      out.tangents.emplace_back(t, skin.tangents[i].w);
    }
  }
  return out;
}

Scene with_reference_skinning(const Scene& scene) {
  Scene out = scene;
  for (Primitive& p : out.primitives) {
    if (!p.skin) continue;
    const SkinnedVertices v = skin_vertices(scene, p);
    for (size_t i = 0; i < v.positions.size(); ++i) {
      p.positions[i] = glm::vec3(v.positions[i]);
      p.normals[i] = glm::vec3(v.normals[i]);
    }
    for (size_t i = 0; i < v.tangents.size() && i < p.tangents.size(); ++i) p.tangents[i] = glm::vec4(v.tangents[i]);
  }
  return out;
}

}  // namespace vkphong::reference
