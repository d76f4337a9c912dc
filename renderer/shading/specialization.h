// The specialisation constants of the lighting code as one table: each row is
// a constant's id, its name (snake_case here and in `vkphong info`; the GLSL
// name is its kCamelCase, glsl_name()), the host's switch that sets it (whose
// default, the uber pipeline's value, is the shaders' default) and what decides it. The GLSL declarations
// (build/shaders/specialization.glsl, written by shading/shader_tables_glsl.cpp)
// and the VkSpecializationMapEntry list (shading/specialization_info.h) are
// made from the rows; so is `vkphong info`'s list. The light types' counts
// (kLightTypes) add one uint row per type, the material maps (kMapSlots) one
// bool per map. A new constant is a field below
// (ShaderFeatures if the scene's analysis finds it, Specialization if it is
// derived) and a row with the next free id; tests/specialization_test.cpp
// checks that the ids are dense and unique and that a shader reads each one.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/light_types.h"
#include "scene/map_slots.h"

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
  // Whether any drawn material has the map, by MapSlot: constant kMapSlots[s].constant_id.
  std::array<bool, kMapSlotCount> maps{};
  bool vertex_colors = false;  // any drawn primitive has COLOR_0
  bool instancing = false;     // any drawn primitive has EXT_mesh_gpu_instancing instances
  bool skinning = false;       // any drawn primitive is skinned (shaders/skinning.glsl)
  // Some triangle's vertex normals can interpolate to a normal that cannot be
  // normalised (can_interpolate_to_zero, scene/normals.h): the face-normal fallback is kept.
  bool normal_fallback = false;
  bool environment = false;  // the render has an environment light

  static ShaderFeatures everything() {  // every switch on, no light count: the uber pipeline's
    ShaderFeatures f;
    for (bool* b : {&f.inverse_square, &f.range_window, &f.custom_attenuation, &f.smooth_spot, &f.warn_spot,
                    &f.schlick, &f.transmission, &f.double_sided, &f.vertex_colors, &f.normal_fallback,
                    &f.environment})
      *b = true;
    f.maps.fill(true);
    return f;
  }
  bool& uses(MapSlot s) { return maps[size_t(s)]; }
  bool uses(MapSlot s) const { return maps[size_t(s)]; }
};

// The specialization constants' values for one pipeline (kSpecConstants).
// `uber` keeps every term and a runtime loop over all lights with a type switch
// per light: the unspecialised pipeline, kept to measure the saving.
struct Specialization : ShaderFeatures {
  Specialization() : ShaderFeatures(everything()) {}
  explicit Specialization(const ShaderFeatures& f) : ShaderFeatures(f), uber(false) {}
  bool uber = true;
  // Derived from SceneRequirements' finer findings (requirements.cpp).
  bool specular = true;                        // any Phong or Blinn highlight
  bool alpha_modes = true;                     // any MASK or BLEND
  bool lights_in_uniform = false;              // bindings.glsl's light_at
  bool flat_constants = false;                 // shaders/flat_constants.glsl
  bool baked_constants = false;                // shaders/baked_constants.glsl
  bool points = false;                         // set from PipelineVariant::topology
  // Phong's per-tile light lists and their lane loads, set per frame where
  // they apply (frame/tiled_lighting.h).
  bool tiled_lights = false, lane_loads = false;
  bool environment_layers = false;             // the --aov environment frame (shade()'s outputs)
  // With baked_constants: the per-draw lighting values, one dword each at ids
  // gpu::kBakedFirstId on (baked_values(), shading/baked_constants.h). Data, not
  // switches: not among constants().
  std::vector<uint32_t> baked_values;

  // Nothing per vertex but position and normal is read: no base colour or
  // other map, no COLOR_0 (ShadingModelInfo::lean_vertex).
  bool untextured_white() const {
    for (bool used : maps)
      if (used) return false;
    return !vertex_colors;
  }

  struct Constant {
    uint32_t id;  // constant_id in the shaders
    std::string name;
    uint32_t value;
  };
  // Every constant, by id, with this pipeline's value.
  std::vector<Constant> constants() const;
};

// One switch: a bool constant set from a field of Specialization.
struct SpecConstantRow {
  uint32_t id;
  const char* name;                // snake_case; GLSL: glsl_name(name)
  bool Specialization::*value;     // the host's switch; its default (the uber pipeline's) is the GLSL's
  const char* decided_by;          // what sets it: the GLSL declaration's comment
};

// Ids stay stable (a pipeline cache or a lean build may name them): a new
// constant takes the next free id after the largest in use, counting the
// light types' (kLightTypes' count_constant_id) and the maps' (kMapSlots'
// constant_id). Ordered by id.
inline constexpr SpecConstantRow kSpecConstants[] = {
    {0, "uber", &Specialization::uber,
     "--uber: every term kept and a runtime loop over frame.options.y lights with a type switch per light; "
     "otherwise the light loops have constant trip counts per type and unused terms fold away"},
    {4, "inverse_square", &Specialization::inverse_square, "any attenuated light falls off as 1/d^2"},
    {5, "range_window", &Specialization::range_window, "any attenuated light has a range"},
    {6, "custom_attenuation", &Specialization::custom_attenuation,
     "any light has extras.attenuation (constant, linear, quadratic)"},
    {7, "smooth_spot", &Specialization::smooth_spot, "any spot light has glTF's smooth cone"},
    {8, "warn_spot", &Specialization::warn_spot, "any spot light has a Warn exponent"},
    {9, "specular", &Specialization::specular, "any lit material has a Phong or Blinn highlight"},
    {10, "schlick", &Specialization::schlick, "any material weighs its highlight by Schlick's W(theta)"},
    {11, "transmission", &Specialization::transmission, "any material transmits (kt)"},
    {12, "double_sided", &Specialization::double_sided, "any material is double-sided"},
    {14, "alpha_modes", &Specialization::alpha_modes, "any material is MASK or BLEND (alpha is read at all)"},
    {15, "lights_in_uniform", &Specialization::lights_in_uniform,
     "the lights are read from the uniform array (bindings.glsl), at most kMaxUniformLights of them, "
     "rather than the storage buffer"},
    {20, "flat_constants", &Specialization::flat_constants,
     "the per-draw lighting values reach the fragment stage as flat varyings (flat_constants.glsl) rather "
     "than uniform loads; chosen per render by the triangles' expected size (renderer/requirements)"},
    {21, "baked_constants", &Specialization::baked_constants,
     "the per-draw lighting values are specialization constants of a pipeline made for one material "
     "(baked_constants.glsl; renderer/requirements decides); wins over kFlatConstants where both could apply"},
    {22, "normal_fallback", &Specialization::normal_fallback,
     "an interpolated normal can fail to normalise (renderer/scene/normals.h); without it the fallback to "
     "the face normal, a per-lane buffer read, folds away"},
    {23, "vertex_colors", &Specialization::vertex_colors,
     "any drawn primitive has COLOR_0 (else every vertex colour is white and its products fold away)"},
    {24, "instancing", &Specialization::instancing,
     "any drawn primitive has EXT_mesh_gpu_instancing instances (the vertex stages read the instance "
     "buffer: instancing.glsl)"},
    {25, "points", &Specialization::points, "this pipeline draws point lists (the vertex stage writes gl_PointSize)"},
    {26, "environment", &Specialization::environment,
     "the render has an environment light (environment.glsl); without one its terms fold away"},
    {27, "tiled_lights", &Specialization::tiled_lights,
     "Phong's point and spot lights come from per-screen-tile lists (tiled_lights.glsl)"},
    {28, "lane_loads", &Specialization::lane_loads,
     "the tiled lights are read one dword per lane and broadcast (lavapipe, where every lane of a subgroup runs)"},
    {29, "skinning", &Specialization::skinning,
     "any drawn primitive is skinned (the vertex stages skin every vertex by the joint buffer: skinning.glsl); "
     "without it nothing of skinning is left in the pipeline"},
    {30, "environment_layers", &Specialization::environment_layers,
     "the second frame of an --aov render with an environment (renderer/frame/environment_layers.h): shade() "
     "hands on the environment's diffuse and reflection alone as the ambient and specular terms"},
};

// The GLSL name of a constant: "param_maps" -> "kParamMaps".
inline std::string glsl_name(const std::string& name) {
  std::string out = "k";
  bool upper = true;
  for (char c : name) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? char(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

// Every constant as the shaders declare it: the rows above, one count per
// light type and one switch per material map.
struct SpecConstant {
  enum class Source : uint8_t { Row, LightCount, Map };
  uint32_t id;
  std::string name;  // snake_case, as constants() and `vkphong info` name it
  Source source;
  size_t index;      // into kSpecConstants, kLightTypes or kMapSlots
  std::string decided_by;
  bool is_count() const { return source == Source::LightCount; }  // a uint, else a bool
};

inline std::vector<SpecConstant> make_spec_constants() {
  std::vector<SpecConstant> all;
  using Source = SpecConstant::Source;
  for (size_t i = 0; i < std::size(kSpecConstants); ++i)
    all.push_back({kSpecConstants[i].id, kSpecConstants[i].name, Source::Row, i, kSpecConstants[i].decided_by});
  for (size_t i = 0; i < kLightTypeCount; ++i)
    all.push_back({kLightTypes[i].count_constant_id, std::string(kLightTypes[i].name) + "_lights", Source::LightCount, i,
                   std::string("how many ") + kLightTypes[i].name + " lights a specialised pipeline loops over"});
  for (size_t i = 0; i < size_t(kMapSlotCount); ++i)
    all.push_back({kMapSlots[i].constant_id, kMapSlots[i].constant, Source::Map, i,
                   std::string("a drawn material has a map in its ") + kMapSlots[i].name + " slot (reads " +
                       kMapSlots[i].channels + "); without one its sampling folds away"});
  std::sort(all.begin(), all.end(), [](const SpecConstant& a, const SpecConstant& b) { return a.id < b.id; });
  return all;
}
// By id (made once: PipelineVariant::key() walks it per draw group).
inline const std::vector<SpecConstant>& spec_constants() {
  static const std::vector<SpecConstant> all = make_spec_constants();
  return all;
}

inline std::vector<Specialization::Constant> Specialization::constants() const {
  std::vector<Constant> c;
  for (const SpecConstant& s : spec_constants()) {
    const uint32_t value = s.source == SpecConstant::Source::LightCount ? lights[s.index]
                           : s.source == SpecConstant::Source::Map      ? uint32_t(maps[s.index])
                                                                        : uint32_t(this->*(kSpecConstants[s.index].value));
    c.push_back({s.id, s.name, value});
  }
  return c;
}

}  // namespace vkphong
