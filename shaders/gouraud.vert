#version 450
#extension GL_GOOGLE_include_directive : require
// Gouraud shading: the model at each vertex with its normal; colours are interpolated.
#include "vertex_lit_vertex.glsl"
