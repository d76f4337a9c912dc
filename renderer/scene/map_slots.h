// The material maps, once (docs/scene-format.md, "Material maps"): every
// place that depends on the set of maps derives from kMapSlots: Material's
// maps (scene.h), the colour space a texture is decoded in, what an unlit
// material drops, the scene's analysis and `vkphong info`'s list, the
// specialization constant that folds a map away when no material has one
// (shading/specialization.h), the GPU material's bits and uv rows, the
// material's descriptor set (binding kBindingMaps + slot, the 1x1 white
// texture when absent) and the shaders' slot numbers, samplers and has_map()
// (build/shaders/material_maps.glsl, written by shading/shader_tables_glsl.cpp).
// A new map is one enumerator and one row here (the build checks both), then
// its reading in scene/gltf_materials.cpp, its use in shaders/texturing.glsl and
// the CPU reference (reference/material_maps.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "util/enum_table.h"

namespace vkphong {

enum class MapSlot : uint8_t { Base, Params, Emissive, Occlusion, Normal };

struct MapSlotInfo {
  MapSlot slot;
  const char* name;      // in messages ("this occlusion map is ignored")
  const char* key;       // GLSL kMap<Key> and <key>_texture; `vkphong info`'s material maps
  const char* gltf;      // the textureInfo(s) read into the slot (scene/gltf_materials.cpp)
  const char* channels;  // the texels' channels read (shaders/texturing.glsl)
  // Linear data rather than sRGB colour: the texture is sampled as UNORM
  // (a texture read both ways gets a linear copy). Params: specularGlossinessTexture is sRGB.
  bool data;
  // More than a colour per pixel: KHR_materials_unlit drops it, and
  // reduced-normals' G-buffer (one colour per pixel) cannot hold it.
  bool beyond_colour;
  // The specialization constant (its snake_case name and id) that is false
  // when no drawn material has the map, so its sampling folds away.
  const char* constant;
  uint32_t constant_id;
};

// Row i is MapSlot(i): binding kBindingMaps + i of the material's set, bit
// (1 << i) of Material.maps.x and .y, uv_rows[2 i] and [2 i + 1].
inline constexpr MapSlotInfo kMapSlots[] = {
    {MapSlot::Base, "base colour", "base", "baseColorTexture, diffuseTexture (spec-gloss), KHR_materials_common diffuse",
     "rgba", false, false, "textures", 13},
    {MapSlot::Params, "metallic-roughness / specular-glossiness", "params",
     "metallicRoughnessTexture, specularGlossinessTexture", "metallic b, roughness g; specular rgb, glossiness a", true,
     true, "param_maps", 16},
    {MapSlot::Emissive, "emissive", "emissive", "emissiveTexture", "rgb", false, true, "emissive_maps", 17},
    {MapSlot::Occlusion, "occlusion", "occlusion", "occlusionTexture", "r", true, true, "occlusion_maps", 18},
    {MapSlot::Normal, "normal", "normal", "normalTexture", "rgb (tangent space)", true, true, "normal_maps", 19},
};
inline constexpr int kMapSlotCount = int(sizeof(kMapSlots) / sizeof(kMapSlots[0]));

static_assert(rows_in_enum_order(kMapSlots, &MapSlotInfo::slot), "kMapSlots: row i is MapSlot(i)");
// A new enumerator fails the build in this switch (-Werror=switch); made the
// last, it then needs its row for the static_assert.
constexpr MapSlot kLastMapSlot = MapSlot::Normal;
constexpr void every_map_slot_has_a_row(MapSlot s) {
  switch (s) {
    case MapSlot::Base:
    case MapSlot::Params:
    case MapSlot::Emissive:
    case MapSlot::Occlusion:
    case MapSlot::Normal: break;
  }
}
static_assert(int(kLastMapSlot) + 1 == kMapSlotCount, "kMapSlots: one row per MapSlot");

constexpr const MapSlotInfo& map_slot_info(MapSlot s) { return kMapSlots[size_t(s)]; }

}  // namespace vkphong
