// The vertex streams the shading models read. Gouraud and Phong share the
// indexed stream; flat shading reads an unshared stream in which every vertex
// carries its triangle's centroid and geometric normal.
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

struct FlatVertex {
  glm::vec3 position;     // world space
  glm::vec3 centroid;     // of its triangle
  glm::vec3 face_normal;  // of its triangle, unit, counter-clockwise side
  glm::vec4 color;        // mean of the triangle's vertex colours
  glm::vec4 uv;           // mean of the triangle's TEXCOORD_0 (xy) and TEXCOORD_1 (zw): the centroid's
};

}  // namespace vkphong
