#version 450
#extension GL_GOOGLE_include_directive : require
// phong.vert with only the position and the normal (phong_vertex.glsl says why).
#ifndef VKPHONG_AOV  // the AOV builds keep every varying: the host never picks this pair with AOVs
#define VKPHONG_LEAN_VARYINGS
#endif
#include "phong_vertex.glsl"
