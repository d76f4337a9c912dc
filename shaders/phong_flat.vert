#version 450
#extension GL_GOOGLE_include_directive : require
// phong.vert, and the per-draw lighting values as flat varyings (flat_constants.glsl).
#define VKPHONG_FLAT_CONSTANTS_OUT
#include "phong_vertex.glsl"
