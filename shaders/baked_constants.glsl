// The per-draw values a shader lights with (Phong's fragment stage, flat's and
// Gouraud's vertex and fragment stages: the frame's eye,
// ambient and specular override, the material's lighting fields, and the
// lights when there are at most kBakedLights) as specialization constants of a
// pipeline made for one material (kBakedConstants): lavapipe folds them into
// the code, as glmark2's compile-time light and material are.
//
// Why: lavapipe (Mesa 22.3) compiles every uniform-buffer and push-constant
// load in a shader into an 8-lane gather (flat_constants.glsl says more);
// flat varyings avoid that but cost per vertex and per triangle. A constant
// costs nothing per invocation, and it folds: a white light's product,
// a (1, 0, 0) attenuation, the highlight model not chosen. The price is one
// pipeline per material (renderer/requirements caps how many). The values are
// the bits of the uniform buffers' (renderer/shading/baked_constants.cpp), so
// the lighting is the same arithmetic on the same numbers.
//
// The layout (ids, order) is gpu_types.h's kBaked*. Included by
// phong_fragment.glsl, vertex_lit_vertex.glsl and vertex_lit_fragment.glsl after bindings.glsl and
// before lighting.glsl; main() calls
// read_draw_constants() first and takes its material from draw_material().
#ifndef VKPHONG_BAKED_CONSTANTS_GLSL
#define VKPHONG_BAKED_CONSTANTS_GLSL

// Four specialization constants at kBakedFirstId + OFFSET .. + 3, and NAME, the vector of them.
#define VKPHONG_BAKED_VEC4(NAME, VEC, SCALAR, ZERO, OFFSET)                        \
  layout(constant_id = kBakedFirstId + (OFFSET)) const SCALAR NAME##_x = ZERO;     \
  layout(constant_id = kBakedFirstId + (OFFSET) + 1) const SCALAR NAME##_y = ZERO; \
  layout(constant_id = kBakedFirstId + (OFFSET) + 2) const SCALAR NAME##_z = ZERO; \
  layout(constant_id = kBakedFirstId + (OFFSET) + 3) const SCALAR NAME##_w = ZERO; \
  const VEC NAME = VEC(NAME##_x, NAME##_y, NAME##_z, NAME##_w);
#define VKPHONG_BAKED_FLOAT4(NAME, OFFSET) VKPHONG_BAKED_VEC4(NAME, vec4, float, 0.0, OFFSET)
#define VKPHONG_BAKED_UINT4(NAME, OFFSET) VKPHONG_BAKED_VEC4(NAME, uvec4, uint, 0u, OFFSET)

VKPHONG_BAKED_FLOAT4(kb_eye, 0)
VKPHONG_BAKED_FLOAT4(kb_ambient, 4)
VKPHONG_BAKED_UINT4(kb_options, 8)
VKPHONG_BAKED_FLOAT4(kb_material_ambient, kBakedMaterialOffset)
VKPHONG_BAKED_FLOAT4(kb_material_diffuse, kBakedMaterialOffset + 4)
VKPHONG_BAKED_FLOAT4(kb_material_specular, kBakedMaterialOffset + 8)
VKPHONG_BAKED_FLOAT4(kb_material_emission, kBakedMaterialOffset + 12)
VKPHONG_BAKED_FLOAT4(kb_material_transmission, kBakedMaterialOffset + 16)
VKPHONG_BAKED_FLOAT4(kb_material_refraction, kBakedMaterialOffset + 20)
VKPHONG_BAKED_UINT4(kb_material_flags, kBakedMaterialOffset + 24)

// Light I's six vectors, in Light's member order, and a function returning them as a Light.
#define VKPHONG_BAKED_LIGHT(I)                                                                    \
  VKPHONG_BAKED_FLOAT4(kb_light##I##_position, kBakedLightsOffset + kBakedLightDwords * I)        \
  VKPHONG_BAKED_FLOAT4(kb_light##I##_direction, kBakedLightsOffset + kBakedLightDwords * I + 4)   \
  VKPHONG_BAKED_FLOAT4(kb_light##I##_intensity, kBakedLightsOffset + kBakedLightDwords * I + 8)   \
  VKPHONG_BAKED_FLOAT4(kb_light##I##_attenuation, kBakedLightsOffset + kBakedLightDwords * I + 12) \
  VKPHONG_BAKED_FLOAT4(kb_light##I##_cone, kBakedLightsOffset + kBakedLightDwords * I + 16)       \
  VKPHONG_BAKED_UINT4(kb_light##I##_kind, kBakedLightsOffset + kBakedLightDwords * I + 20)        \
  Light baked_light##I() {                                                                        \
    return Light(kb_light##I##_position, kb_light##I##_direction, kb_light##I##_intensity,        \
                 kb_light##I##_attenuation, kb_light##I##_cone, kb_light##I##_kind);              \
  }
// kBakedLights of them (gpu_types.h).
VKPHONG_BAKED_LIGHT(0)
VKPHONG_BAKED_LIGHT(1)
VKPHONG_BAKED_LIGHT(2)
VKPHONG_BAKED_LIGHT(3)

// What lighting.glsl reads as `frame` in this shader (set by read_draw_constants()).
FrameConstants g_baked_frame;

// view_axis (the depth AOV) stays a uniform load.
void read_draw_constants() {
  g_baked_frame = frame;  // copied, not selected with ?: (the uniform block's type is another SPIR-V type)
  if (kBakedConstants) g_baked_frame = frame_with_lighting(kb_eye, kb_ambient, kb_options);
}

// The draw's material with its lighting fields from the constants (the map
// fields, read only in textured scenes, stay uniform loads).
Material draw_material() {
  if (!kBakedConstants) return material;
  return material_with_lighting(vec4[6](kb_material_ambient, kb_material_diffuse, kb_material_specular,
                                        kb_material_emission, kb_material_transmission, kb_material_refraction),
                                kb_material_flags);
}

// light_at() for lighting.glsl: the constants when every light has them. The
// specialised light loops have constant trip counts and unroll, so `i` is a
// constant and the choice folds.
Light baked_light_at(uint i) {
  if (!kBakedConstants || specialised_light_count() > kBakedLights) return light_at(i);
  if (i == 0u) return baked_light0();
  if (i == 1u) return baked_light1();
  if (i == 2u) return baked_light2();
  return baked_light3();
}

#define frame g_baked_frame
#define light_at baked_light_at
#endif
