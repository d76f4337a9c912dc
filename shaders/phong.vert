#version 450
#extension GL_GOOGLE_include_directive : require
// Phong shading: pass the world-space position and normal on; the model runs per fragment.
#include "phong_vertex.glsl"
