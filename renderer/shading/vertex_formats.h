// The vertex streams the shading models read, both indexed: SmoothVertex for
// all but flat, FlatVertex for flat (a provoking-vertex layout of the same
// mesh: scene/provoking_layout.h).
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

// A triangle's values on the vertex that provokes it (its first): flat.vert
// lights the triangle with them, once. The position is the vertex's own.
struct FlatVertex {
  glm::vec3 position;  // world space, the vertex's
  glm::vec3 normal;    // the triangle's unit face normal
  glm::vec4 color;     // the mean of its vertices' COLOR_0
  glm::vec4 uv;        // the means of their TEXCOORD_0 (xy) and TEXCOORD_1 (zw): the centroid's
  glm::vec3 centroid;  // where it is lit
};

}  // namespace vkphong
