// What a render is asked for, independent of the scene.
#pragma once

#include <optional>

#include "scene/scene.h"

namespace vkphong {

struct RenderSettings {
  int width = 0, height = 0;                 // 0: default_image_size()
  std::optional<ShadingModel> shading;       // overrides every material's
  std::optional<SpecularModel> specular;     // overrides every lit material's
  int camera = -1;                           // -1: the scene's first, or a framing one
  Precision precision = Precision::Fp32;     // of the lighting arithmetic
  bool aov = false;                          // also the normal, depth and each term as layers
  bool uber = false;                         // every term, runtime switches: to measure specialisation
  int reduced_step = 2;                      // reduced-normals: lattice period s (lit pixels: 1 in s)
};

}  // namespace vkphong
