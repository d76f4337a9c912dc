// What a render is asked for, independent of the scene (read by requirements/
// and frame/, so it sits below both).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "image/environment_map.h"
#include "scene/default_lights.h"
#include "scene/scene.h"

namespace vkphong {

// The colour attachments' format (render_target.h maps it to Vulkan). The EXR
// written stays 32-bit float unless --half: this is what the GPU stores into.
enum class ColorFormat { Rgba32f, Rgba16f };

struct RenderSettings {
  int width = 0, height = 0;                 // 0: default_image_size()
  std::optional<ShadingModel> shading;       // overrides every material's
  std::optional<SpecularModel> specular;     // overrides every lit material's
  int camera = kFirstCamera;                 // an index into Scene::cameras, or one of these:
  static constexpr int kFirstCamera = -1;    // the scene's first, or a framing one when it has none
  static constexpr int kFramingCamera = -2;  // a framing one even when the scene has cameras (--camera auto)
  Precision precision = Precision::Fp32;     // of the lighting arithmetic
  bool aov = false;                          // also the normal, depth and each term as layers
  bool uber = false;                         // every term, runtime switches: to measure specialisation
  int reduced_step = 2;                      // reduced-normals: lattice period s (lit pixels: 1 in s)
  ColorFormat color_format = ColorFormat::Rgba32f;  // see docs/lavapipe-knobs.md for why this default
  int samples = 1;                           // MSAA samples per pixel, averaged (resolved) into one
  LightsMode lights = LightsMode::Auto;      // read by resolve_lighting(), before the frame is prepared
  // Each frame clears and renders only the screen-space bounds of what it
  // draws (frame/render_area.h); false: the whole image, every frame.
  bool bounded_render_area = true;
  // Phong pipelines with each material's lighting values compiled in
  // (Specialization::baked_constants) when a scene's Phong draws use at most
  // this many materials: each is a pipeline (~50 ms of lavapipe compile time)
  // and saves a few ms per frame. 1, a render's: only where it adds no
  // pipeline; the bench, which draws a frame many times, takes
  // SceneRequirements::kMaxBakedMaterials; 0: never (tests that need the
  // uniform-buffer arithmetic bit for bit).
  uint32_t max_baked_materials = 1;
  // Phong past the baked light count: a screen tile drops the point and spot
  // lights whose contribution to it is bounded by this / (their number), so
  // what it drops adds up to at most this per pixel and channel
  // (frame/light_tiles.h). Negative: every tile keeps every light.
  double light_cull_error = 1.0 / 4096.0;
  // The environment light, rotated and scaled (scene/environment.h's
  // resolve_environment); none: no environment term, no cost.
  std::shared_ptr<const EnvironmentMap> environment;
  // With aov and an environment: the frame whose ambient and specular layers
  // are the environment's two terms alone (frame/environment_layers.h; the
  // renderer sets it for its second frame).
  bool environment_layers = false;
};

}  // namespace vkphong
