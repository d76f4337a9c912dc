// The vertex stream the shading models read: one indexed stream for all
// (flat shading's per-triangle inputs are gpu::FlatTriangle, by triangle).
#pragma once

#include <glm/glm.hpp>

namespace vkphong {

struct SmoothVertex {
  glm::vec3 position;  // world space
  glm::vec3 normal;    // world space, unit
  glm::vec4 color;     // COLOR_0, white when absent
  glm::vec4 uv;        // xy: TEXCOORD_0, zw: TEXCOORD_1 (each (0, 0) when the maps do not read it)
  glm::vec4 tangent;   // world space, w: handedness (normal maps; 0 when absent)
};

}  // namespace vkphong
