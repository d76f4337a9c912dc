// Data layouts shared by the C++ host code and the GLSL shaders (std140/std430
// compatible: only vec4, uvec4 and mat4 members, so both sides agree on every
// offset without padding rules). Included by GLSL and by C++.
#ifndef VKPHONG_GPU_TYPES_H
#define VKPHONG_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace vkphong::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#define VKPHONG_CONST inline constexpr uint
#else
#define VKPHONG_CONST const uint
#endif

// Light.kind.x: the light's type, LightTypeInfo::gpu_tag (renderer/scene/
// light_types.h); the shaders name the tags in the generated light_types.glsl.
// Material.flags.x and FrameConstants.options.x (0 there: no override)
VKPHONG_CONST kSpecularNone = 0;
VKPHONG_CONST kSpecularPhong = 1;
VKPHONG_CONST kSpecularBlinn = 2;

// Descriptor set 0.
VKPHONG_CONST kBindingFrame = 0;
VKPHONG_CONST kBindingLights = 1;
VKPHONG_CONST kBindingMaterials = 2;
VKPHONG_CONST kBindingFaceNormals = 3;
// The draw's material as a uniform block: one element of the uniform material
// buffer, chosen per draw by the binding's dynamic offset.
VKPHONG_CONST kBindingMaterial = 4;
// The lights as a uniform array when there are at most kMaxUniformLights
// (specialization constant kLightsInUniform); more stay in kBindingLights.
// 128 x 96 bytes = 12 KiB, within every device's maxUniformBufferRange (>= 16 KiB).
VKPHONG_CONST kBindingUniformLights = 5;
VKPHONG_CONST kMaxUniformLights = 128;
// EXT_mesh_gpu_instancing's per-instance transforms (Instance), read by the
// vertex stages at gl_InstanceIndex (a draw's firstInstance is its first
// entry) when specialization constant kInstancing is set; entry 0 is the
// identity, the one instance of every primitive without instances.
VKPHONG_CONST kBindingInstances = 6;
// The environment light's SH coefficients and prefiltered lobe levels (shaders/environment.glsl).
VKPHONG_CONST kBindingEnvironment = 7;
// Phong's per-tile light lists past the baked light count (specialization
// constant kTiledLights, shaders/tiled_lights.glsl, renderer/frame/light_tiles.h):
// every light as a uniform array of kMaxTiledLights (48 KiB: lavapipe's
// maxUniformBufferRange is 64 KiB), and per kLightTilePixels-square screen tile
// one bit per point and spot light (a storage buffer), set where the light's
// contribution to the tile can exceed the frame's error bound.
VKPHONG_CONST kBindingTiledLights = 10;
VKPHONG_CONST kBindingLightTiles = 11;
VKPHONG_CONST kMaxTiledLights = 512;
VKPHONG_CONST kLightTilePixels = 16;
// Skinning on the GPU (shaders/skinning.glsl), read by the vertex stages when
// specialization constant kSkinning is set: the joint matrices (mat4, [0] the
// identity; updated per frame), and a SkinVertex per vertex of the smooth
// stream and of the flat stream (their vertex buffers hold the bind pose).
// Numbered apart from the bindings above so that others can be added there.
VKPHONG_CONST kBindingJoints = 12;
VKPHONG_CONST kBindingSkinVertices = 13;
VKPHONG_CONST kBindingFlatSkinVertices = 14;
// Descriptor set 1 (kSetTexture), one per material, bound per draw: binding
// kBindingMaps + slot is the material's map in that slot (kMap*), or a 1x1
// white texture. (Not an array indexed by material: lavapipe lacks
// shaderSampledImageArrayDynamicIndexing.)
VKPHONG_CONST kSetTexture = 1;
VKPHONG_CONST kBindingMaps = 0;
// The number of map slots (kMapSlots, renderer/scene/map_slots.h, which the
// shaders get as the generated material_maps.glsl: the slots kMap*, one bit
// each of Material.maps.x and .y); frame/gpu_scene.cpp checks the two agree.
VKPHONG_CONST kMapCount = 5;
// Material.maps.z: how the base and params texels become kd, ks, n (scene.h TexelModel).
VKPHONG_CONST kTexelFactors = 0;
VKPHONG_CONST kTexelMetallicRoughness = 1;
VKPHONG_CONST kTexelSpecularGlossiness = 2;
// Material.flags.y: lit, CONSTANT (emission and ambient only), or the
// emission times COLOR_0 alone (unlit points and lines, scene.h
// Material::vertex_colored_emission).
VKPHONG_CONST kShadeConstant = 0;
VKPHONG_CONST kShadeLit = 1;
VKPHONG_CONST kShadeColoredEmission = 2;
VKPHONG_CONST kShadeUnlit = 3;           // KHR_materials_unlit: diffuse x COLOR_0 as emission, nothing else
// Material.texture.x when the material has no base colour texture.
VKPHONG_CONST kNoTexture = 0xffffffffu;
// Material.texture.y: glTF alphaMode.
VKPHONG_CONST kAlphaOpaque = 0;
VKPHONG_CONST kAlphaMask = 1;
VKPHONG_CONST kAlphaBlend = 2;

// Baked constants (Specialization::baked_values, shaders/baked_constants.glsl):
// a Phong pipeline made for one material gets the per-draw lighting values as
// specialization constants, one dword each from id kBakedFirstId on: the
// frame's eye, ambient and options (offset 0), the material's ambient,
// diffuse, specular, emission, transmission, refraction and flags (offset
// kBakedMaterialOffset), then per light, at most kBakedLights of them, its
// position, direction, intensity, attenuation, cone and kind (offset
// kBakedLightsOffset + kBakedLightDwords x light).
VKPHONG_CONST kBakedFirstId = 64;
VKPHONG_CONST kBakedMaterialOffset = 12;
VKPHONG_CONST kBakedLightsOffset = 40;
VKPHONG_CONST kBakedLightDwords = 24;
VKPHONG_CONST kBakedLights = 4;

struct Material {
  vec4 ambient;       // rgb: ka x colour, w: alphaCutoff (MASK)
  vec4 diffuse;       // rgb: kd x colour, w: opacity
  vec4 specular;      // rgb: ks x specular colour, w: shininess n
  vec4 emission;      // rgb, w: ambient_per_specular (scene.h: how COLOR_0 tints)
  vec4 transmission;  // rgb: kt, w: nt
  vec4 refraction;    // x: eta2 / eta1, yzw: specular_tinted (the part of ks COLOR_0 multiplies)
  uvec4 flags;        // x: specular model, y: kShade*, z: double sided, w: Schlick W(theta)
  uvec4 texture;      // x: base colour texture (kNoTexture: none), y: alpha mode
  uvec4 maps;         // x: bit per map present, y: bit per map on TEXCOORD_1, z: texel model (kTexel*)
  vec4 pbr_colour;    // rgb: baseColorFactor / diffuseFactor; w: metallicFactor / glossinessFactor
  vec4 pbr_specular;  // rgb: specularFactor (spec-gloss); w: roughnessFactor (metallic-roughness)
  vec4 map_params;    // x: occlusion strength, y: normal scale
  // Per map slot, KHR_texture_transform's matrix rows: u' = dot(uv_rows[2 slot].xyz, (u, v, 1)),
  // v' = dot(uv_rows[2 slot + 1].xyz, (u, v, 1)).
  vec4 uv_rows[2u * kMapCount];
};

// One instance: world = model x vertex; normals go through `normal` (the
// cofactor matrix of model's upper 3x3, sign kept: the inverse transpose up
// to a positive scale, defined for singular scales too); renormalised after.
struct Instance {
  mat4 model;
  mat4 normal;
};

// One vertex's skin: up to 8 joints (indices into the joint matrices) and
// their weights, normalised by the loader to sum to 1.
struct SkinVertex {
  vec4 position;    // xyz: the bind position (flat's corners read it)
  uvec4 joints[2];  // influences 0-3, 4-7
  vec4 weights[2];
  uvec4 corners;    // flat stream: the indices of the triangle's three vertices it lights (w unused)
};

struct Light {
  vec4 position;     // xyz world position (point, spot)
  vec4 direction;    // xyz unit direction the light travels, w: range (0 = none)
  vec4 intensity;    // rgb: colour x intensity, w: Warn exponent s
  vec4 attenuation;  // a0, a1, a2 (used when kind.y == 1)
  vec4 cone;         // x: cos(inner cone angle), y: cos(outer cone angle)
  uvec4 kind;        // x: light type, y: custom attenuation, z: Warn spot model
};

struct FrameConstants {
  mat4 view_proj;    // world to clip, Vulkan conventions (y down, depth reversed)
  vec4 eye;          // homogeneous: (position, 1) of a perspective camera, (unit direction towards it, 0) of an orthographic one
  vec4 view_axis;    // xyz unit direction the camera looks along, w: -dot(position, xyz); depth = dot(P, xyz) + w
  vec4 ambient;      // rgb: the scene's Ia
  uvec4 options;     // x: specular override, y: light count, z: light tile columns, w: the tile list of every light (kTiledLights)
};

// Per draw.
struct DrawConstants {
  uint material;
  uint first_triangle;  // into the face-normal buffer
};

#ifdef __cplusplus
}  // namespace vkphong::gpu
#endif
#undef VKPHONG_CONST
#endif
