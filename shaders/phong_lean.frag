#version 450
#extension GL_GOOGLE_include_directive : require
// phong.frag reading only the interpolated position and normal (phong_lean.vert).
#ifndef VKPHONG_AOV  // the AOV builds keep every varying: the host never picks this pair with AOVs
#define VKPHONG_LEAN_VARYINGS
#endif
#include "phong_fragment.glsl"
