#version 450
#extension GL_GOOGLE_include_directive : require
// phong_lean.frag with the per-screen-tile light lists (phong_tiled.frag says why apart).
#define VKPHONG_LEAN_VARYINGS  // never with AOVs: CMakeLists.txt builds no AOV permutation of a lean pair
#define VKPHONG_TILED_LIGHTS
#include "phong_fragment.glsl"
