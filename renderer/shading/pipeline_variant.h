// What distinguishes one pipeline from another: the shading model (its own
// shader pair), the precision of the lighting arithmetic and whether the
// fragment shader also writes the AOV attachments (both compile-time
// permutations of the same sources, see CMakeLists.txt).
#pragma once

#include <string>

#include "scene/scene.h"

namespace vkphong {

struct PipelineVariant {
  ShadingModel model = ShadingModel::Phong;
  Precision precision = Precision::Fp32;
  bool aov = false;

  int key() const { return (int(model) * 3 + int(precision)) * 2 + int(aov); }
  std::string name() const {
    return std::string(to_string(model)) + "/" + to_string(precision) + (aov ? "/aov" : "");
  }
};
inline constexpr int kPipelineVariantCount = kShadingModelCount * 3 * 2;

inline int precision_bits(Precision p) { return p == Precision::Fp16 ? 16 : p == Precision::Fp64 ? 64 : 32; }

}  // namespace vkphong
