// The shading models, once: what every layer needs to know of a model (its
// name, its shader files, where it lights, what a frame of it costs) is its
// row in kShadingModels. A new model is one enumerator, its shader files (in
// CMakeLists.txt's SHADER_SOURCES) and one row here; the bench's flops
// estimate, the pipelines, the names in messages and the every-model tests
// follow the table.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "util/enum_table.h"

namespace vkphong {

// Where the lighting model is evaluated. The order indexes pipeline arrays.
// Hybrid, FastPhong and ReducedNormals: the lecture's ways to get Phong's
// quality nearer Gouraud's cost (docs/lighting.md, "Faster Phong").
enum class ShadingModel : uint8_t { Flat, Gouraud, Phong, Hybrid, FastPhong, ReducedNormals };

// Where a model evaluates the lighting equation.
enum class LightingStage : uint8_t {
  Triangle,           // per triangle (flat: on the vertex that provokes it; fast-phong: per point of it, in the geometry shader)
  Vertex,             // in the vertex shader; the fragments interpolate
  VertexAndFragment,  // per vertex, and again per fragment where the vertices cannot tell
  Fragment,           // per fragment
  Deferred,           // per pixel of a G-buffer, in compute passes (frame/reduced_normals_pass)
};

// The bench's flops estimate of a frame (bench/runner.cpp): lighting
// evaluations = vertex x vs invocations + fragment x fs invocations +
// primitive x gs primitives + lit_pixel x lit pixels, plus quadratic_fragment x
// fs invocations of fast-phong's per-fragment polynomial.
struct ShadingCost {
  double vertex = 0, fragment = 0, primitive = 0, lit_pixel = 0, quadratic_fragment = 0;
};

struct ShadingModelInfo {
  ShadingModel model;
  const char* name;  // --shading, extras.shading, reports
  // The pipeline's shader files (embedded SPIR-V names); geometry may be null.
  const char* vertex;
  const char* geometry;
  const char* fragment;
  LightingStage stage;
  // Draws the per-triangle stream (FlatVertex: each triangle's centroid, face
  // normal, mean colour and coordinates on the vertex that provokes it) that
  // GpuScene builds for its draws, instead of the shared SmoothVertex one.
  bool per_triangle_inputs;
  ShadingCost cost;
  // The pair used instead of vertex/fragment with Specialization::flat_constants
  // (the per-draw values as flat varyings); null: the model has one pair.
  const char* flat_constants_vertex = nullptr;
  const char* flat_constants_fragment = nullptr;
  // The pair used for an untextured scene without COLOR_0 or AOVs (Gouraud's:
  // also single-sided), declaring only the varyings such a scene needs
  // (lavapipe fetches and stores every declared one); null: none.
  const char* lean_vertex = nullptr;
  const char* lean_fragment = nullptr;
  // Its fragment shader reads the per-draw values from specialization
  // constants with Specialization::baked_constants (shaders/baked_constants.glsl):
  // one pipeline per material then.
  bool baked_constants = false;
  // Its shaders read the face-normal buffer (bindings.glsl's face_normal(), by
  // gl_PrimitiveID): GpuScene uploads it only for a scene drawn with such a model.
  bool reads_face_normals = false;
};

inline constexpr ShadingModelInfo kShadingModels[] = {
    // Once per triangle, on the vertex that provokes it (a vertex that provokes
    // none is lit too: vs invocations count every evaluation).
    {ShadingModel::Flat, "flat", "flat.vert", nullptr, "flat.frag", LightingStage::Triangle, true, {1, 0, 0, 0, 0},
     nullptr, nullptr, "flat_lean.vert", "flat_lean.frag", true},
    {ShadingModel::Gouraud, "gouraud", "gouraud.vert", nullptr, "gouraud.frag", LightingStage::Vertex, false,
     {1, 0, 0, 0, 0}, nullptr, nullptr, "gouraud_lean.vert", "gouraud_lean.frag", true},
    {ShadingModel::Phong, "phong", "phong.vert", nullptr, "phong.frag", LightingStage::Fragment, false, {0, 1, 0, 0, 0},
     "phong_flat.vert", "phong_flat.frag", "phong_lean.vert", "phong_lean.frag", true},
    // Gouraud's vertex evaluations plus the per-fragment specular on flagged
    // triangles only (unflagged ones skip it, docs/shading-hybrid.md); the flag
    // count is not in the statistics, so every fragment is counted as a whole
    // evaluation: an upper bound.
    {ShadingModel::Hybrid, "hybrid", "hybrid.vert", "hybrid.geom", "hybrid.frag", LightingStage::VertexAndFragment,
     false, {1, 1, 0, 0, 0}, nullptr, nullptr, nullptr, nullptr, false, true},
    // Phong's vertex stage as it is; the geometry shader lights six points per
    // triangle it emits (the back faces it drops return before shading); each
    // fragment then evaluates the polynomial.
    {ShadingModel::FastPhong, "fast-phong", "phong.vert", "fast_phong.geom", "fast_phong.frag", LightingStage::Triangle,
     false, {0, 0, 6, 0, 1}, nullptr, nullptr, nullptr, nullptr, false, true},
    // Opaque/MASK draws fill the G-buffer that frame/reduced_normals_pass lights
    // per lit pixel; BLEND draws and per-texel materials are Phong, forward.
    {ShadingModel::ReducedNormals, "reduced-normals", "phong.vert", nullptr, "reduced_normals_gbuffer.frag",
     LightingStage::Deferred, false, {0, 0, 0, 1, 0}},
};
inline constexpr int kShadingModelCount = int(sizeof(kShadingModels) / sizeof(kShadingModels[0]));

static_assert(rows_in_enum_order(kShadingModels, &ShadingModelInfo::model), "kShadingModels: row i is ShadingModel(i)");
// A new enumerator fails the build in this switch (-Werror=switch); made the
// last, it then needs its row for the static_assert.
constexpr ShadingModel kLastShadingModel = ShadingModel::ReducedNormals;
constexpr void every_shading_model_has_a_row(ShadingModel m) {
  switch (m) {
    case ShadingModel::Flat:
    case ShadingModel::Gouraud:
    case ShadingModel::Phong:
    case ShadingModel::Hybrid:
    case ShadingModel::FastPhong:
    case ShadingModel::ReducedNormals: break;
  }
}
static_assert(int(kLastShadingModel) + 1 == kShadingModelCount, "kShadingModels: one row per ShadingModel");

constexpr const ShadingModelInfo& shading_model_info(ShadingModel m) { return kShadingModels[size_t(m)]; }

constexpr std::array<ShadingModel, kShadingModelCount> all_shading_models() {
  std::array<ShadingModel, kShadingModelCount> all{};
  for (int i = 0; i < kShadingModelCount; ++i) all[size_t(i)] = kShadingModels[i].model;
  return all;
}
inline constexpr std::array<ShadingModel, kShadingModelCount> kAllShadingModels = all_shading_models();

}  // namespace vkphong
