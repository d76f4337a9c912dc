#version 450
#extension GL_GOOGLE_include_directive : require
// gouraud.vert with only the position, the normal and the front colour (phong_vertex.glsl says why).
#ifndef VKPHONG_AOV  // the AOV builds keep every varying: the host never picks this pair with AOVs
#define VKPHONG_LEAN_VARYINGS
#endif
#include "vertex_lit_vertex.glsl"
