#version 450
#extension GL_GOOGLE_include_directive : require
// phong.frag with lighting.glsl's per-screen-tile light lists (tiled_lights.glsl),
// picked only for a pipeline with kTiledLights set (shading/pipelines.cpp). The
// other Phong pipelines leave the lists' code out of their SPIR-V: lavapipe
// builds a module's whole code before the constant removes it, and the lists'
// unrolled walks raised every render's peak memory by ~18 MB.
#define VKPHONG_TILED_LIGHTS
#include "phong_fragment.glsl"
