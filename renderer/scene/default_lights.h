// The lights a render uses when the scene brings none: a key light, a fill
// light and a small ambient term, all fixed in camera space so they follow
// whichever camera draws the frame (--camera N, or the framing one). They are
// plain directional lights and an ambient Ia of the lecture's model, so every
// shading model, AOV, precision and the CPU reference see them unchanged.
// The rig, its reasons and its values: docs/scene-format.md, "Default lights".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// --lights: auto (the rig exactly when the scene has no lighting of its own),
// scene (the file's lights only, even none), default (the rig, replacing the file's).
enum class LightsMode : uint8_t { Auto, Scene, Default };
const char* to_string(LightsMode m);
std::optional<LightsMode> parse_lights_mode(const std::string& s);

// A light (punctual, KHR_materials_common or distributed) or a non-zero ambient.
bool has_own_lighting(const Scene& scene);
bool uses_default_lights(const Scene& scene, LightsMode mode);

// In camera space (+X right, +Y up, the camera looking down -Z): where each
// light comes from (unit, towards the light) and its intensity Il.
struct CameraSpaceLight {
  const char* name;
  glm::dvec3 towards_light;
  double intensity;
};
// Key: up-left, in front of the model, (-1, 1, 1)/sqrt(3); fill: right, a
// little below, weaker, (2, -1, 2)/3.
extern const CameraSpaceLight kDefaultKey, kDefaultFill;
inline constexpr double kDefaultAmbient = 0.2;  // Ia, grey

// The rig's lights in world space for `camera` (its rotation; scale ignored).
std::vector<Light> default_lights(const Camera& camera);
// Replaces scene.lights and scene.ambient by the rig for `camera` and sets
// scene.default_lights.
void apply_default_lights(Scene& scene, const Camera& camera);

}  // namespace vkphong
