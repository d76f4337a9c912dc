#version 450
#extension GL_GOOGLE_include_directive : require
// gouraud.frag reading only the interpolated front colour (gouraud_lean.vert).
#ifndef VKPHONG_AOV  // the AOV builds keep every varying: the host never picks this pair with AOVs
#define VKPHONG_LEAN_VARYINGS
#endif
#include "vertex_lit_fragment.glsl"
