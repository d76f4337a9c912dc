#version 450
#extension GL_GOOGLE_include_directive : require
// phong.frag reading only the interpolated position and normal (phong_lean.vert).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#include "phong_fragment.glsl"
