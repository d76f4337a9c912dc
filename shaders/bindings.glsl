// Resources every shading model's shaders see (layouts in gpu_types.h).
// Lavapipe compiles a storage-buffer load into a loop over the SIMD lanes with
// a bounds check per lane; a uniform load is one scalar read (issue 15): the
// per-fragment data comes from uniform blocks wherever it fits.
#include "gpu_types.h"
#include "specialization.glsl"

layout(set = 0, binding = kBindingFrame, std140) uniform FrameBlock { FrameConstants frame; };
layout(set = 0, binding = kBindingMaterial, std140) uniform MaterialBlock { Material material; };
layout(set = 0, binding = kBindingUniformLights, std140) uniform UniformLightBlock { Light uniform_lights[kMaxUniformLights]; };
layout(set = 0, binding = kBindingLights, std430) readonly buffer LightBlock { Light lights[]; };
layout(set = 0, binding = kBindingFaceNormals, std430) readonly buffer FaceNormalBlock { vec4 face_normals[]; };
layout(push_constant) uniform DrawBlock { DrawConstants draw; };

// Light i of the light buffer (lighting.glsl's order); the branch not taken
// folds away when the pipeline is specialised.
Light light_at(uint i) {
  if (kLightsInUniform) return uniform_lights[i];
  return lights[i];
}

// How many lights a specialised pipeline loops over (lighting.glsl's loops).
uint specialised_light_count() { return kDirectionalLights + kPointLights + kSpotLights; }

// The frame and the draw's material with their lighting fields taken from
// elsewhere (flat_constants.glsl's flat inputs, baked_constants.glsl's
// specialization constants); every other field stays the uniform block's.
FrameConstants frame_with_lighting(vec4 eye, vec4 ambient, uvec4 options) {
  FrameConstants f = frame;
  f.eye = eye;
  f.ambient = ambient;
  f.options = options;
  return f;
}
// fields: ambient, diffuse, specular, emission, transmission, refraction (Material's order).
Material material_with_lighting(vec4 fields[6], uvec4 flags) {
  Material m = material;
  m.ambient = fields[0];
  m.diffuse = fields[1];
  m.specular = fields[2];
  m.emission = fields[3];
  m.transmission = fields[4];
  m.refraction = fields[5];
  m.flags = flags;
  return m;
}

// Distance from the camera's position along its view axis (the depth AOV).
float view_depth(vec3 P) { return dot(P, frame.view_axis.xyz) + frame.view_axis.w; }

// The geometric normal of the draw's triangle `primitive` (gl_PrimitiveID).
vec3 face_normal(uint primitive) { return face_normals[draw.first_triangle + primitive].xyz; }
