// The per-draw values a fragment shader lights with (the frame's eye, ambient
// and specular override, the material's lighting fields, and the lights when
// there are at most kFlatLights), handed from the vertex stage as flat varyings.
//
// Why: lavapipe (Mesa 22.3) compiles every uniform-buffer and push-constant
// load in a fragment shader into an 8-lane gather with a bounds check per lane,
// about 18 instructions per dword per 8 fragments, repeated for every 8
// fragments: the ~30 dwords Phong reads were over half of its compiled
// fragment shader (docs/peers.md). A flat input is set up once per triangle and
// read once per 4x4 block. The values arrive bit for bit (flat interpolation
// copies), so the lighting and the image are the same.
//
// The vertex shader defines VKPHONG_FLAT_CONSTANTS_OUT and calls
// write_flat_constants(); the fragment shader includes this after
// bindings.glsl and before lighting.glsl, calls read_draw_constants() first in
// main() and takes its material from draw_material(). Fields the specialised
// fragment shader does not read are dropped with their varyings at link time.
// Needs bindings.glsl.
#ifndef VKPHONG_FLAT_CONSTANTS_GLSL
#define VKPHONG_FLAT_CONSTANTS_GLSL

// kFlatConstants (specialization.glsl) chooses this path: never with kUber (a
// dynamic light count); off for dense meshes, where the cost per vertex and
// per triangle exceeds the saving per fragment (docs/peers.md).
#define VKPHONG_FLAT_LIGHTS 2
const uint kFlatLights = VKPHONG_FLAT_LIGHTS;

#ifdef VKPHONG_FLAT_CONSTANTS_OUT
#define VKPHONG_FLAT flat out
#else
#define VKPHONG_FLAT flat in
#endif
// Locations 5-26, after the interpolated varyings of phong.vert (0-4).
layout(location = 5) VKPHONG_FLAT vec4 fc_frame[2];  // eye, ambient
layout(location = 7) VKPHONG_FLAT uvec4 fc_options;
layout(location = 8) VKPHONG_FLAT vec4 fc_material[6];  // ambient, diffuse, specular, emission, transmission, refraction
layout(location = 14) VKPHONG_FLAT uvec4 fc_material_flags;
layout(location = 15) VKPHONG_FLAT vec4 fc_lights[5 * VKPHONG_FLAT_LIGHTS];  // position, direction, intensity, attenuation, cone
layout(location = 25) VKPHONG_FLAT uvec4 fc_light_kinds[VKPHONG_FLAT_LIGHTS];
#undef VKPHONG_FLAT

#ifdef VKPHONG_FLAT_CONSTANTS_OUT
// Writes what the specialised fragment shader can read, nothing more: lavapipe
// keeps every written output in each vertex (and sets it up per triangle)
// whether the fragment shader reads it or not. Each condition is a superset of
// where lighting.glsl reads the field.
void write_flat_constants() {
  if (!kFlatConstants) return;
  fc_frame[0] = frame.eye;
  fc_frame[1] = frame.ambient;
  if (kSpecular) fc_options = frame.options;
  Material m = material;
  fc_material[0] = m.ambient;
  fc_material[1] = m.diffuse;
  if (kSpecular) fc_material[2] = m.specular;
  fc_material[3] = m.emission;
  if (kTransmission) {
    fc_material[4] = m.transmission;
    fc_material[5] = m.refraction;
  }
  fc_material_flags = m.flags;
  for (uint i = 0u; i < kFlatLights; ++i) {
    if (i >= specialised_light_count() || specialised_light_count() > kFlatLights) break;  // see flat_lights()
    // lighting.glsl's order: the directional lights, then the point lights, then the spots.
    bool directional = i < kDirectionalLights, spot = i >= kDirectionalLights + kPointLights;
    Light l = light_at(i);
    if (!directional) fc_lights[5u * i] = l.position;
    if (!directional ? spot || kRangeWindow : true) fc_lights[5u * i + 1u] = l.direction;  // range in w
    fc_lights[5u * i + 2u] = l.intensity;
    if (!directional && kCustomAttenuation) fc_lights[5u * i + 3u] = l.attenuation;
    if (spot) fc_lights[5u * i + 4u] = l.cone;
    if (!directional && (kCustomAttenuation || kWarnSpot)) fc_light_kinds[i] = l.kind;
  }
}
#else
// What lighting.glsl reads as `frame` in this shader (set by read_draw_constants()).
FrameConstants g_flat_frame;

// The fields not handed over (view_axis for the AOVs) stay uniform loads.
void read_draw_constants() {
  g_flat_frame = frame;  // copied, not selected with ?: (the uniform block's type is another SPIR-V type)
  if (kFlatConstants) g_flat_frame = frame_with_lighting(fc_frame[0], fc_frame[1], fc_options);
}

// The draw's material with its lighting fields from the flat inputs (the map
// fields, read only in textured scenes, stay uniform loads).
Material draw_material() {
  if (!kFlatConstants) return material;
  return material_with_lighting(fc_material, fc_material_flags);
}

// Whether the lights travel flat: only when all of them fit, so that the light
// loops (at most kFlatLights iterations) unroll and index the inputs with
// constants. With more lights a loop may stay a loop, and a dynamic index
// into the inputs beside the buffer read would cost both (sphere:20000 with 64
// lights: 740-764 ms with 2 of them flat against 340-563 ms with none,
// interleaved); then every light is a uniform load, as without flat constants.
bool flat_lights() { return kFlatConstants && specialised_light_count() <= kFlatLights; }

// light_at() for lighting.glsl: the lights from the flat inputs when they all fit.
Light flat_light_at(uint i) {
  if (!flat_lights()) return light_at(i);
  return Light(fc_lights[5u * i], fc_lights[5u * i + 1u], fc_lights[5u * i + 2u], fc_lights[5u * i + 3u],
               fc_lights[5u * i + 4u], fc_light_kinds[i]);
}

#define frame g_flat_frame
#define light_at flat_light_at
#endif
#endif
