#version 450
// Flat shading: one colour per triangle, not interpolated.
#extension GL_GOOGLE_include_directive : require
#define VKPHONG_FLAT_SHADING
#include "vertex_lit_fragment.glsl"
