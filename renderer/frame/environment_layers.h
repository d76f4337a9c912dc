// The environment's two AOV layers. An --aov frame already uses lavapipe's 8
// colour attachments (shading/attachments.h), so with an environment the
// renderer draws the frame twice: once as ever, whose ambient and specular
// layers hold the environment's terms too, and once with
// RenderSettings::environment_layers, whose ambient and specular layers hold
// them alone (the same draws, interpolation and texel scaling: shade() swaps
// its outputs, lighting.glsl). merge_environment_layers() turns the pair into
// one image whose layers each hold one term and sum to the beauty.
#pragma once

#include "image/image.h"

namespace vkphong {

// Appends environment_diffuse.R/G/B and environment_specular.R/G/B to `frame`
// from the second frame's ambient and specular layers, and takes them out of
// its own ambient and specular layers. Each environment layer is at most the
// layer it came out of (a difference of two rounded values, or fast-phong's
// clamped quadratics, could otherwise dip below 0), so every layer stays >= 0
// and the layers still sum to the beauty. Both images are the same size with
// the AOV channels.
void merge_environment_layers(Image& frame, const Image& environment_frame);

}  // namespace vkphong
