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

namespace vkphong {

// What a scene uses that a specialization constant switches as it is (the
// counts per light type, each attenuation law and spot model, Schlick,
// transmission, double-sided faces, each material map): found by analyse()
// (SceneRequirements is one) and handed to the pipelines as a whole.
struct ShaderFeatures {
  std::array<uint32_t, kLightTypeCount> lights{};  // by LightType: constant kLightTypes[t].count_constant_id
  bool inverse_square = false, range_window = false, custom_attenuation = false;  // attenuated types' laws
  bool smooth_spot = false, warn_spot = false;  // the cone models of types with a cone
  bool schlick = false, transmission = false, double_sided = false;
  // Material maps beyond the base colour in use (MapSlot Params, Emissive, Occlusion, Normal).
  bool param_maps = false, emissive_maps = false, occlusion_maps = false, normal_maps = false;
  bool vertex_colors = false;  // any drawn primitive has COLOR_0
  bool instancing = false;     // any drawn primitive has EXT_mesh_gpu_instancing instances
  bool skinning = false;       // any drawn primitive is skinned (id 29: shaders/skinning.glsl)
  // Some triangle's vertex normals can interpolate to a normal that cannot be
  // normalised (can_interpolate_to_zero, scene/normals.h): the face-normal fallback is kept.
  bool normal_fallback = false;
  bool environment = false;  // the render has an environment light (id 26)

  static ShaderFeatures everything() {  // every switch on, no light count: the uber pipeline's
    ShaderFeatures f;
    for (bool* b : {&f.inverse_square, &f.range_window, &f.custom_attenuation, &f.smooth_spot, &f.warn_spot,
                    &f.schlick, &f.transmission, &f.double_sided, &f.param_maps, &f.emissive_maps,
                    &f.occlusion_maps, &f.normal_maps, &f.vertex_colors, &f.normal_fallback, &f.environment})
      *b = true;
    return f;
  }
};

// The specialization constants of the lighting code (shaders/specialization.glsl).
// `uber` keeps every term and a runtime loop over all lights with a type switch
// per light: the unspecialised pipeline, kept to measure the saving.
struct Specialization : ShaderFeatures {
  Specialization() : ShaderFeatures(everything()) {}
  explicit Specialization(const ShaderFeatures& f) : ShaderFeatures(f), uber(false) {}
  bool uber = true;
  // Derived from SceneRequirements' finer findings (requirements.cpp).
  bool specular = true;                        // any Phong or Blinn highlight
  bool textures = true, alpha_modes = true;    // any base colour texture; any MASK or BLEND
  bool lights_in_uniform = false;              // id 15 (bindings.glsl's light_at)
  bool flat_constants = false;                 // id 20 (shaders/flat_constants.glsl)
  bool baked_constants = false;                // id 21 (shaders/baked_constants.glsl)
  bool points = false;                         // id 25: set from PipelineVariant::topology
  // ids 27, 28: Phong's per-tile light lists and their lane loads, set per
  // frame where they apply (frame/tiled_lighting.h).
  bool tiled_lights = false, lane_loads = false;
  // With baked_constants: the per-draw lighting values, one dword each at ids
  // gpu::kBakedFirstId on (baked_values(), shading/baked_constants.h). Data, not
  // switches: not among constants().
  std::vector<uint32_t> baked_values;

  // Nothing per vertex but position and normal is read: no base colour or
  // other map, no COLOR_0 (ShadingModelInfo::lean_vertex).
  bool untextured_white() const {
    return !textures && !param_maps && !emissive_maps && !occlusion_maps && !normal_maps && !vertex_colors;
  }

  struct Constant {
    uint32_t id;  // constant_id in the shaders
    std::string name;
    uint32_t value;
  };
  // Every constant, by id (the light counts' ids from kLightTypes).
  std::vector<Constant> constants() const {
    std::vector<Constant> c = {{0, "uber", uber},
                               {4, "inverse_square", inverse_square},
                               {5, "range_window", range_window},
                               {6, "custom_attenuation", custom_attenuation},
                               {7, "smooth_spot", smooth_spot},
                               {8, "warn_spot", warn_spot},
                               {9, "specular", specular},
                               {10, "schlick", schlick},
                               {11, "transmission", transmission},
                               {12, "double_sided", double_sided},
                               {13, "textures", textures},
                               {14, "alpha_modes", alpha_modes},
                               {15, "lights_in_uniform", lights_in_uniform},
                               {16, "param_maps", param_maps},
                               {17, "emissive_maps", emissive_maps},
                               {18, "occlusion_maps", occlusion_maps},
                               {19, "normal_maps", normal_maps},
                               {20, "flat_constants", flat_constants},
                               {21, "baked_constants", baked_constants},
                               {22, "normal_fallback", normal_fallback},
                               {23, "vertex_colors", vertex_colors},
                               {24, "instancing", instancing},
                               {25, "points", points},
                               {26, "environment", environment},
                               {27, "tiled_lights", tiled_lights},
                               {28, "lane_loads", lane_loads},
                               {29, "skinning", skinning}};
    for (const LightTypeInfo& t : kLightTypes)
      c.push_back({t.count_constant_id, std::string(t.name) + "_lights", lights[size_t(t.type)]});
    std::sort(c.begin(), c.end(), [](const Constant& a, const Constant& b) { return a.id < b.id; });
    return c;
  }
};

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
