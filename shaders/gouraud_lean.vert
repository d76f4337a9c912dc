#version 450
#extension GL_GOOGLE_include_directive : require
// gouraud.vert with only the position, the normal and the front colour (phong_vertex.glsl says why).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#include "vertex_lit_vertex.glsl"
