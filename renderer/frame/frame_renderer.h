// Renders a scene: resolves the camera and image size, prepares the frame
// (prepared_frame.h), draws it and reads it back. `render` and `bench` share
// it. Creates only the pipelines the scene uses, and keeps them for later frames.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "frame/prepared_frame.h"
#include "image/image.h"
#include "scene/scene.h"
#include "shading/render_settings.h"

namespace vkphong {
namespace vk { class Context; }
class PipelineSet;
class PipelineCache;
class GpuTextures;

struct RenderResult {
  Image image;                  // R, G, B, A (coverage) [+ AOV layers], row 0 at the top
  Camera camera;                // the camera used
  double gpu_draw_ms = 0.0;     // timestamp queries around the draws
  int pipelines_created = 0;
  double pipeline_creation_ms = 0.0;
  std::vector<std::string> notes;  // e.g. "no camera in the scene: ..."
};

// 1024 wide; the height follows the camera's native aspect (camera.h) when it
// has one, else 768.
void default_image_size(const Scene& scene, int camera_index, int& width, int& height);
// The camera a render uses: `index` (RenderSettings::camera: or the first) of
// the scene's, else one framing the bounds at the image's aspect. Notes say
// when a framing camera is placed and when the image's aspect is not the camera's.
Camera choose_camera(const Scene& scene, int index, int width, int height, std::vector<std::string>* notes);

// settings.lights: gives `scene` the default rig (scene/default_lights.h),
// placed for the camera a render with `settings` uses, when asked for or
// (auto) when the scene has no lighting of its own, and says so in `notes`.
// Returns whether it did. Call it once, before render() or prepare(), which
// draw scene.lights and scene.ambient as they are (so the CPU reference, given
// the same scene, sees the same lights).
bool resolve_lighting(Scene& scene, const RenderSettings& settings, std::vector<std::string>* notes);

struct FrameRendererOptions {
  // Render into a linear, mapped colour image and read it in place when the
  // device supports that (lavapipe does); false: copy through a buffer.
  bool in_place_readback = true;
  // Where the pipeline cache lives between runs (PipelineCache::default_path);
  // none: in memory only. Problems with the file become `warnings`.
  std::optional<std::string> pipeline_cache_path;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const vk::Context& ctx, const FrameRendererOptions& options = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  RenderResult render(const Scene& scene, const RenderSettings& settings);

  // Uploads `scene`'s textures now, taking their texels (each Texture::rgba
  // is freed as soon as it is on the device: GpuTextures::TakeTexels), and
  // keeps them for every frame of the same Scene::textures_id, which then
  // needs no texels. A scene without an id (0) is left as it is.
  void take_textures(Scene& scene);
  // The same with textures uploaded elsewhere: frames of `textures_id` draw `textures`.
  void keep_textures(std::shared_ptr<const GpuTextures> textures, uint64_t textures_id);

  // The frame ready to be drawn repeatedly; `camera`, `width` and `height` are
  // resolved as render() does, and `notes` receives what render() would say.
  std::unique_ptr<PreparedFrame> prepare(const Scene& scene, const RenderSettings& settings, Camera* camera = nullptr,
                                         std::vector<std::string>* notes = nullptr);
  int pipelines_created() const;
  double pipeline_creation_ms() const;
  // Saves the pipeline cache if it has anything new; returns warnings (and the load's).
  std::vector<std::string> save_pipeline_cache();

 private:
  // The pipelines for one colour format and sample count (pipeline state
  // fixes both), created when a frame first asks for that pair.
  PipelineSet& pipelines_for(const RenderSettings& settings);

  const vk::Context& ctx_;
  bool in_place_readback_;  // asked for; per format, only where the device can
  std::vector<std::string> cache_warnings_;
  std::unique_ptr<PipelineCache> cache_;
  std::map<std::pair<ColorFormat, int>, std::unique_ptr<PipelineSet>> pipelines_;
  // The last frame's textures on the device, by Scene::textures_id: a
  // sequence's frames (one GltfSource) upload them and make their mip chains once.
  std::shared_ptr<const GpuTextures> kept_textures_;
  uint64_t kept_textures_id_ = 0;
};

}  // namespace vkphong
