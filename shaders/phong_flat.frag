#version 450
#extension GL_GOOGLE_include_directive : require
// Phong shading with the per-draw values from flat varyings (phong_flat.vert, flat_constants.glsl).
#define VKPHONG_FLAT_CONSTANTS_IN
#include "phong_fragment.glsl"
