#version 450
// Gouraud shading: the interpolated vertex colour, nothing else per fragment.
#extension GL_GOOGLE_include_directive : require
#include "vertex_lit_fragment.glsl"
