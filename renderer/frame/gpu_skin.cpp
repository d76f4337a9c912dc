#include "frame/gpu_skin.h"

#include <algorithm>

namespace vkphong {

bool has_skinned_primitive(const Scene& scene) {
  return std::any_of(scene.primitives.begin(), scene.primitives.end(), [](const Primitive& p) { return p.skin != nullptr; });
}

gpu::SkinVertex skin_vertex(const SkinBinding& skin, uint32_t i, const glm::uvec4& corners) {
  gpu::SkinVertex v{};
  v.position = glm::vec4(skin.positions[i], 1.0f);
  for (int s = 0; s < 2; ++s) {
    v.joints[s] = skin.joints[s][i];
    v.weights[s] = skin.weights[s][i];
  }
  v.corners = corners;
  return v;
}

gpu::SkinVertex unskinned_vertex(const glm::vec3& position, const glm::uvec4& corners) {
  gpu::SkinVertex v{};
  v.position = glm::vec4(position, 1.0f);
  v.weights[0] = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // joint 0: the identity
  v.corners = corners;
  return v;
}

std::vector<glm::mat4> gpu_joint_matrices(const Scene& scene) {
  std::vector<glm::mat4> out;
  for (const glm::dmat4& m : scene.joint_matrices) out.emplace_back(m);
  if (out.empty()) out.emplace_back(1.0f);
  return out;
}

}  // namespace vkphong
