// What distinguishes one pipeline from another: the shading model (its own
// shader pair), the precision of the lighting arithmetic and whether the
// fragment shader also writes the AOV attachments (both compile-time
// permutations of the same sources, see CMakeLists.txt).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace vkphong {

// The specialization constants of the lighting code (shaders/specialization.glsl,
// same order). `uber` keeps every term and a runtime loop over all lights with a
// type switch per light: the unspecialised pipeline, kept to measure the saving.
struct Specialization {
  bool uber = true;
  uint32_t directional_lights = 0, point_lights = 0, spot_lights = 0;
  static_assert(sizeof(kLightTypes) / sizeof(kLightTypes[0]) == 3,
                "a new light type needs its count here and in values()/names(), its constant in "
                "shaders/specialization.glsl, and its loop in shade() (lighting.glsl) and highlight_bound.glsl");
  bool inverse_square = true, range_window = true, custom_attenuation = true;
  bool smooth_spot = true, warn_spot = true;
  bool specular = true, schlick = true, transmission = true, double_sided = true;
  bool textures = true, alpha_modes = true;  // appended: ids 13, 14
  bool lights_in_uniform = false;             // appended: id 15 (bindings.glsl's light_at)
  // Material maps beyond the base colour (appended: ids 16 to 19).
  bool param_maps = true, emissive_maps = true, occlusion_maps = true, normal_maps = true;
  bool flat_constants = false;  // appended: id 20 (shaders/flat_constants.glsl)

  std::vector<uint32_t> values() const {
    return {uber, directional_lights, point_lights, spot_lights, inverse_square, range_window, custom_attenuation,
            smooth_spot, warn_spot, specular, schlick, transmission, double_sided, textures, alpha_modes,
            lights_in_uniform, param_maps, emissive_maps, occlusion_maps, normal_maps, flat_constants};
  }
  static std::vector<const char*> names() {
    return {"uber", "directional_lights", "point_lights", "spot_lights", "inverse_square", "range_window",
            "custom_attenuation", "smooth_spot", "warn_spot", "specular", "schlick", "transmission", "double_sided",
            "textures", "alpha_modes", "lights_in_uniform", "param_maps", "emissive_maps", "occlusion_maps",
            "normal_maps", "flat_constants"};
  }
};

struct PipelineVariant {
  ShadingModel model = ShadingModel::Phong;
  Precision precision = Precision::Fp32;
  bool aov = false;
  Specialization specialization;
  // BLEND materials: "over" blending, depth test without depth writes.
  bool blend = false;

  // Identifies the pipeline: every field that changes the compiled code or state.
  std::vector<uint32_t> key() const {
    std::vector<uint32_t> k = {uint32_t(model), uint32_t(precision), uint32_t(aov), uint32_t(blend)};
    for (uint32_t v : specialization.values()) k.push_back(v);
    return k;
  }
  std::string name() const {
    return std::string(to_string(model)) + "/" + to_string(precision) + (aov ? "/aov" : "") + (blend ? "/blend" : "") +
           (specialization.uber ? "/uber" : "/specialised");
  }
};

inline int precision_bits(Precision p) { return p == Precision::Fp16 ? 16 : p == Precision::Fp64 ? 64 : 32; }

}  // namespace vkphong
