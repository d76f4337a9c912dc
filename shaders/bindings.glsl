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
layout(set = 0, binding = kBindingFlatTriangles, std430) readonly buffer FlatTriangleBlock { FlatTriangle flat_triangles[]; };
layout(push_constant) uniform DrawBlock { DrawConstants draw; };

// Light i of the light buffer (lighting.glsl's order); the branch not taken
// folds away when the pipeline is specialised.
Light light_at(uint i) {
  if (kLightsInUniform) return uniform_lights[i];
  return lights[i];
}

// The geometric normal of the draw's triangle `primitive` (gl_PrimitiveID).
vec3 face_normal(uint primitive) { return face_normals[draw.first_triangle + primitive].xyz; }
