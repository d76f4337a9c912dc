// Resources every shading model's shaders see (layouts in gpu_types.h).
#include "gpu_types.h"

layout(set = 0, binding = kBindingFrame, std140) uniform FrameBlock { FrameConstants frame; };
layout(set = 0, binding = kBindingLights, std430) readonly buffer LightBlock { Light lights[]; };
layout(set = 0, binding = kBindingMaterials, std430) readonly buffer MaterialBlock { Material materials[]; };
layout(set = 0, binding = kBindingFaceNormals, std430) readonly buffer FaceNormalBlock { vec4 face_normals[]; };
layout(push_constant) uniform DrawBlock { DrawConstants draw; };
