#version 450
#extension GL_GOOGLE_include_directive : require
// gouraud.frag reading only the interpolated front colour (gouraud_lean.vert).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#include "vertex_lit_fragment.glsl"
