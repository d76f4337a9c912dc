#ifndef VKPHONG_SPECIALIZATION_GLSL
#define VKPHONG_SPECIALIZATION_GLSL
// Specialization constants of the lighting code, set per pipeline from the
// scene's requirements (renderer/requirements; same order as
// Specialization::values()). With kUber the pipeline keeps every term and loops
// over frame.options.y lights with a type switch per light; otherwise the light
// loops have constant trip counts per type and unused terms fold away.
layout(constant_id = 0) const bool kUber = true;
// ids 1-3: the light counts per type, kDirectionalLights, kPointLights and
// kSpotLights, with the light tags and loops, generated from the C++ table
// (renderer/scene/light_types.h); the next new light type takes id 26.
#include "light_types.glsl"
layout(constant_id = 4) const bool kInverseSquare = true;
layout(constant_id = 5) const bool kRangeWindow = true;
layout(constant_id = 6) const bool kCustomAttenuation = true;
layout(constant_id = 7) const bool kSmoothSpot = true;
layout(constant_id = 8) const bool kWarnSpot = true;
layout(constant_id = 9) const bool kSpecular = true;
layout(constant_id = 10) const bool kSchlick = true;
layout(constant_id = 11) const bool kTransmission = true;
layout(constant_id = 12) const bool kDoubleSided = true;
// Appended (ids stay stable): whether any material samples a base colour
// texture, and whether any is MASK or BLEND (alpha is read at all).
layout(constant_id = 13) const bool kTextures = true;
layout(constant_id = 14) const bool kAlphaModes = true;
// Appended: the lights are read from the uniform array (bindings.glsl) rather
// than the storage buffer (at most kMaxUniformLights of them).
layout(constant_id = 15) const bool kLightsInUniform = false;
// Appended: whether any material has a metallic-roughness or
// specular-glossiness map (per-texel kd, ks, n), an emissive, an occlusion or
// a normal map. Without one, its sampling and arithmetic fold away.
layout(constant_id = 16) const bool kParamMaps = true;
layout(constant_id = 17) const bool kEmissiveMaps = true;
layout(constant_id = 18) const bool kOcclusionMaps = true;
layout(constant_id = 19) const bool kNormalMaps = true;
// Appended: the per-draw lighting values reach the fragment stage as flat
// varyings (flat_constants.glsl) rather than uniform loads; chosen per render
// by the triangles' expected size (renderer/requirements).
layout(constant_id = 20) const bool kFlatConstants = false;
// Appended: the per-draw lighting values are specialization constants of a
// pipeline made for one material (baked_constants.glsl; renderer/requirements
// decides). Wins over kFlatConstants where both could apply.
layout(constant_id = 21) const bool kBakedConstants = false;
// Appended: whether an interpolated normal can fail to normalise (some
// triangle's vertex normals can cancel: renderer/scene/normals.h). Without it
// the fallback to the face normal, a per-lane buffer read, folds away.
layout(constant_id = 22) const bool kNormalFallback = true;
// Appended: whether any drawn primitive has COLOR_0 (else every vertex colour
// is white and its interpolation and products fold away).
layout(constant_id = 23) const bool kVertexColors = true;
// Appended: whether any drawn primitive has EXT_mesh_gpu_instancing
// instances (the vertex stages then read the instance buffer:
// instancing.glsl), and whether this pipeline draws point lists (the vertex
// stage writes gl_PointSize).
layout(constant_id = 24) const bool kInstancing = false;
layout(constant_id = 25) const bool kPoints = false;
// Appended: whether the render has an environment light (environment.glsl);
// without one its terms fold away.
layout(constant_id = 26) const bool kEnvironment = true;
// Appended: Phong's point and spot lights come from per-screen-tile lists
// (shaders/tiled_lights.glsl), and whether those lights are read one dword per
// lane and broadcast (lavapipe, where every lane of a subgroup runs).
layout(constant_id = 27) const bool kTiledLights = false;
layout(constant_id = 28) const bool kLaneLoads = false;
// Appended: whether any drawn primitive is skinned (the vertex stages then
// skin every vertex by the joint buffer: skinning.glsl); without it nothing of
// skinning is left in the pipeline.
layout(constant_id = 29) const bool kSkinning = false;
#endif
