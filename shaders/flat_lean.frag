#version 450
#extension GL_GOOGLE_include_directive : require
// flat.frag reading only the front colour (flat_lean.vert).
#ifndef VKPHONG_AOV  // the AOV builds keep every varying: the host never picks this pair with AOVs
#define VKPHONG_LEAN_VARYINGS
#endif
#define VKPHONG_FLAT_SHADING
#include "vertex_lit_fragment.glsl"
