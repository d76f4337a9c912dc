#version 450
#extension GL_GOOGLE_include_directive : require
// flat.vert with only the position, the face normal, the centroid and the front colour (phong_vertex.glsl says why).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#define VKPHONG_FLAT_SHADING
#include "vertex_lit_vertex.glsl"
