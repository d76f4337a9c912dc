// What distinguishes one pipeline from another: the shading model (its own
// shader pair), the precision of the lighting arithmetic and whether the
// fragment shader also writes the AOV attachments (both compile-time
// permutations of the same sources, see CMakeLists.txt).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "shading/attachments.h"
#include "shading/specialization.h"

namespace vkphong {

struct PipelineVariant {
  ShadingModel model = ShadingModel::Phong;
  Precision precision = Precision::Fp32;
  bool aov = false;
  Specialization specialization;
  // BLEND materials: "over" blending, depth test without depth writes.
  bool blend = false;
  // With Specialization::baked_constants: the one material this pipeline draws.
  std::optional<uint32_t> baked_material;
  // How the frame holds its beauty without AOVs (shading/attachments.h): the
  // attachments a pipeline draws into.
  BeautyLayout beauty = BeautyLayout::Planes;
  // What the draws assemble: triangle lists, line lists or point lists.
  Topology topology = Topology::Triangles;

  // Identifies the pipeline: every field that changes the compiled code or state.
  std::vector<uint32_t> key() const {
    std::vector<uint32_t> k = {uint32_t(model), uint32_t(precision), uint32_t(aov), uint32_t(blend)};
    for (const Specialization::Constant& c : specialization.constants()) k.push_back(c.value);
    k.push_back(baked_material.value_or(~0u));
    k.push_back(uint32_t(beauty));
    k.push_back(uint32_t(topology));
    k.insert(k.end(), specialization.baked_values.begin(), specialization.baked_values.end());
    return k;
  }
  std::string name() const {
    return std::string(to_string(model)) + "/" + to_string(precision) + (aov ? "/aov" : "") + (blend ? "/blend" : "") +
           (specialization.uber ? "/uber" : "/specialised") +
           (baked_material ? "/material " + std::to_string(*baked_material) : "") +
           (topology != Topology::Triangles ? std::string("/") + to_string(topology) : "");
  }
};

inline int precision_bits(Precision p) { return p == Precision::Fp16 ? 16 : p == Precision::Fp64 ? 64 : 32; }

}  // namespace vkphong
