#version 450
#extension GL_GOOGLE_include_directive : require
// Flat shading: the model once per triangle, on the vertex that provokes it,
// at the triangle's centroid with its face normal; its colours are flat.
#define VKPHONG_FLAT_SHADING
#include "vertex_lit_vertex.glsl"
