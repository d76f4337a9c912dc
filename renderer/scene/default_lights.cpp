#include "scene/default_lights.h"

namespace vkphong {

namespace {

// Chosen so a white diffuse surface never exceeds 1: the most a normal can
// collect is |0.8 k + 0.3 f| + 0.2 = 0.9986 (k, f the unit directions towards
// key and fill, 101 degrees apart), and a surface facing the camera gets 0.86:
// readable shading, nothing clipped by the base colours real files use (<= 1).
// Intensities as three.js's glTF viewer (ambient 0.3, one camera-attached
// directional 0.8 pi, whose BRDF divides by pi); directions as a three-point
// key and fill (glTF-Sample-Viewer: a key and a fill at half intensity).
const double kInvSqrt3 = 0.5773502691896258;

}  // namespace

const CameraSpaceLight kDefaultKey{"vkphong default key light", glm::dvec3(-kInvSqrt3, kInvSqrt3, kInvSqrt3), 0.8};
const CameraSpaceLight kDefaultFill{"vkphong default fill light", glm::dvec3(2.0, -1.0, 2.0) / 3.0, 0.3};

const char* to_string(LightsMode m) {
  switch (m) {
    case LightsMode::Auto: return "auto";
    case LightsMode::Scene: return "scene";
    case LightsMode::Default: return "default";
  }
  return "?";
}

std::optional<LightsMode> parse_lights_mode(const std::string& s) {
  for (LightsMode m : {LightsMode::Auto, LightsMode::Scene, LightsMode::Default})
    if (s == to_string(m)) return m;
  return std::nullopt;
}

bool has_own_lighting(const Scene& scene) { return !scene.lights.empty() || scene.ambient != glm::dvec3(0.0); }

bool uses_default_lights(const Scene& scene, LightsMode mode) {
  return mode == LightsMode::Default || (mode == LightsMode::Auto && !has_own_lighting(scene));
}

std::vector<Light> default_lights(const Camera& camera) {
  std::vector<Light> out;
  for (const CameraSpaceLight* c : {&kDefaultKey, &kDefaultFill}) {
    Light l;
    l.name = c->name;
    l.type = LightType::Directional;
    l.intensity = glm::dvec3(c->intensity);
    l.direction = glm::normalize(glm::dvec3(camera.camera_to_world * glm::dvec4(-c->towards_light, 0.0)));
    out.push_back(l);
  }
  return out;
}

void apply_default_lights(Scene& scene, const Camera& camera) {
  scene.lights = default_lights(camera);
  scene.ambient = glm::dvec3(kDefaultAmbient);
  scene.default_lights = true;
}

}  // namespace vkphong
