// The light types, once: every other place that depends on the set of types
// (the light buffer's order and tags, the specialization constants counting
// each type, the shaders' light loops, `vkphong info`) derives from kLightTypes.
// shaders/ get it as the generated light_types.glsl (renderer/shading/
// light_types_glsl.cpp) and specialization.glsl (shader_tables_glsl.cpp). A
// new type is one enumerator and one row here (the build checks both); the
// build then names what must say how it lights (reference/lighting.cpp's
// switches, -Werror=switch), and
// LightingModelTest.EachLightTypeAloneMatchesTheReference fails until a test
// scene has one and lighting.glsl lights it as the reference does.
#pragma once

#include <cstddef>
#include <cstdint>

#include "util/enum_table.h"

namespace vkphong {

enum class LightType : uint8_t { Directional, Point, Spot };

struct LightTypeInfo {
  LightType type;
  const char* name;            // in `vkphong info`: "2 point", JSON lights.point, constant point_lights
  const char* glsl_tag;        // the GLSL name of gpu_tag (Light.kind.x)
  const char* glsl_count;      // the GLSL name of the specialization constant counting this type
  uint32_t gpu_tag;            // Light.kind.x
  uint32_t count_constant_id;  // constant_id of glsl_count (shading/specialization.h numbers them all)
  bool attenuated;             // falls off with distance (SceneRequirements' attenuation laws)
  bool cone;                   // has a spot cone (SceneRequirements' spot models)
};

// In the light buffer's order: the lights of kLightTypes[0], then of [1], ...
// (a type's range starts at the sum of the counts before it). A new type takes
// the next free constant_id after the largest in shading/specialization.h's
// kSpecConstants (Specialization.ConstantIdsAreDenseAndUnique checks).
inline constexpr LightTypeInfo kLightTypes[] = {
    {LightType::Directional, "directional", "kLightDirectional", "kDirectionalLights", 0, 1, false, false},
    {LightType::Point, "point", "kLightPoint", "kPointLights", 1, 2, true, false},
    {LightType::Spot, "spot", "kLightSpot", "kSpotLights", 2, 3, true, true},
};
inline constexpr size_t kLightTypeCount = sizeof(kLightTypes) / sizeof(kLightTypes[0]);

static_assert(rows_in_enum_order(kLightTypes, &LightTypeInfo::type) &&
                  rows_in_enum_order(kLightTypes, &LightTypeInfo::gpu_tag),
              "kLightTypes: row i is LightType(i), GPU tag i");
// A new enumerator fails the build in this switch (-Werror=switch); made the
// last, it then needs its row for the static_assert.
constexpr LightType kLastLightType = LightType::Spot;
constexpr void every_light_type_has_a_row(LightType t) {
  switch (t) {
    case LightType::Directional:
    case LightType::Point:
    case LightType::Spot: break;
  }
}
static_assert(size_t(kLastLightType) + 1 == kLightTypeCount, "kLightTypes: one row per LightType");

constexpr const LightTypeInfo& light_type_info(LightType t) { return kLightTypes[size_t(t)]; }

}  // namespace vkphong
