#include "scene/primitive_shading.h"

#include "scene/shading_models.h"

namespace vkphong {
namespace {

// What reduced-normals' G-buffer cannot hold: one colour (COLOR_0 x base
// texel) per pixel is all it stores, so per-texel ks, n, emission,
// occlusion or normals (any map but the base colour, or a base colour that
// also tints a metallic highlight) need the whole material per fragment.
bool needs_per_fragment_material(const Material& m) {
  for (const MapSlotInfo& map : kMapSlots)
    if (map.beyond_colour && m.has_map(map.slot)) return true;
  return m.has_map(MapSlot::Base) && m.texel_model == TexelModel::MetallicRoughness && m.metallic > 0.0;
}

}  // namespace

ShadingModel requested_shading(const Material& m, std::optional<ShadingModel> override_model) {
  return override_model ? *override_model : m.shading.value_or(ShadingModel::Phong);
}

ShadingModel shading_of(const Scene& scene, const Primitive& p, std::optional<ShadingModel> override_model) {
  const Material& m = scene.materials[p.material];
  const ShadingModel model = requested_shading(m, override_model);
  // Flat's provoking layout, hybrid's and fast-phong's geometry shaders and the
  // G-buffer's face normals are per triangle: points and lines are lit per vertex
  // (Gouraud) or per fragment (Phong, for every model but Gouraud).
  if (p.topology != Topology::Triangles) return model == ShadingModel::Gouraud ? model : ShadingModel::Phong;
  // A deferred model (reduced-normals) defers only what its G-buffer holds; the
  // rest is Phong, forward (as BLEND draws are).
  if (shading_model_info(model).stage == LightingStage::Deferred && needs_per_fragment_material(m))
    return ShadingModel::Phong;
  return model;
}

}  // namespace vkphong
