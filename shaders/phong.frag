#version 450
#extension GL_GOOGLE_include_directive : require
// Phong shading: the model per fragment (phong_fragment.glsl), the per-draw values from uniform loads.
#include "phong_fragment.glsl"
