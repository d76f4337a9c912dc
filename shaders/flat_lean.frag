#version 450
#extension GL_GOOGLE_include_directive : require
// flat.frag reading only the front colour (flat_lean.vert).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#define VKPHONG_FLAT_SHADING
#include "vertex_lit_fragment.glsl"
