// What a scene needs from the shaders, found once after loading: which light
// types and how many, which attenuation and spot models, which terms. The
// pipelines are specialised from it (specialization constants), so lavapipe's
// compiler drops every term and light loop the scene does not use.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>
#include <utility>

#include "scene/scene.h"
#include "shading/pipeline_variant.h"
#include "shading/render_settings.h"

namespace vkphong {

// The ShaderFeatures base: what analyse() found that the constants switch as it is.
struct SceneRequirements : ShaderFeatures {
  uint32_t lights_of(LightType t) const { return lights[size_t(t)]; }
  bool default_lights = false;  // the lights and ambient are vkphong's rig (resolve_lighting), not the file's
  // Terms and material features, over the materials the primitives use.
  bool phong_specular = false, blinn_specular = false;
  bool emission = false, ambient = false, constant_materials = false;
  bool generated_normals = false;
  uint32_t textures = 0;  // distinct base colour textures the drawn materials sample
  bool alpha_opaque = false, alpha_mask = false, alpha_blend = false;  // alphaMode of the drawn materials
  // Image pixels per scene triangle: large triangles get the per-draw values as
  // flat varyings (Specialization::flat_constants), small ones uniform loads.
  double pixels_per_triangle = 0.0;
  // Distinct materials of the draws whose model can bake them
  // (ShadingModelInfo::baked_constants), and how many may be (RenderSettings).
  uint32_t bakeable_materials = 0, max_baked_materials = 0;
  // Requested by the render.
  bool aov = false;
  // How the beauty is held without AOVs (shading/attachments.h): one RGBA
  // attachment for a deferred model's compute passes; else planes, with an A
  // plane where some draw's alpha can be other than its coverage (BLEND,
  // MSAA's partial coverage), alpha in the R plane's sign bit otherwise.
  BeautyLayout beauty = BeautyLayout::Planes;
  bool uber = false;  // --uber: every pipeline keeps every term (Specialization{})
  Precision precision = Precision::Fp32;
  std::vector<ShadingModel> shading_models;  // in use, in enum order
  // The (model, BLEND, topology) triples in use, each with its materials: one pipeline
  // each, or one per material with baked constants.
  struct DrawGroup {
    ShadingModel model;
    bool blend;
    std::vector<uint32_t> materials;  // ascending
    Topology topology = Topology::Triangles;  // one pipeline per topology drawn
  };
  std::vector<DrawGroup> draws;
  std::vector<std::string> reasons;          // one line per shading model: why it is in use

  // The most materials whose pipelines get baked constants (one pipeline each):
  // 4 add at most ~150 ms of pipeline creation (docs/peers.md).
  static constexpr uint32_t kMaxBakedMaterials = 4;
  Specialization specialization() const;  // the constants every pipeline of this render gets
  std::vector<PipelineVariant> pipeline_variants() const;
  // How `model`'s lighting stage gets the per-draw lighting values in this
  // render: "baked constants", "flat varyings" or "uniform loads" (the bench JSON's per_draw_values).
  const char* per_draw_values(ShadingModel model) const;
};

SceneRequirements analyse(const Scene& scene, const RenderSettings& settings);

// Human-readable and JSON forms, for `vkphong info`.
std::string describe(const SceneRequirements& r);
std::string to_json(const SceneRequirements& r, const Scene& scene);

}  // namespace vkphong
