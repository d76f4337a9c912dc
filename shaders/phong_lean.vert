#version 450
#extension GL_GOOGLE_include_directive : require
// phong.vert with only the position and the normal (phong_vertex.glsl says why).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#include "phong_vertex.glsl"
