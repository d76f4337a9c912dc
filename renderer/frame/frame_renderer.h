// Records and submits one frame of a scene and reads it back: the path that
// `render` (and later `bench`) share. Creates only the pipelines the scene uses.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "image/image.h"
#include "scene/scene.h"

namespace vkphong {
namespace vk { class Context; }
class PipelineSet;

struct RenderSettings {
  int width = 0, height = 0;                 // 0: default_image_size()
  std::optional<ShadingModel> shading;       // overrides every material's
  std::optional<SpecularModel> specular;     // overrides every lit material's
  int camera = -1;                           // -1: the scene's first, or a framing one
  Precision precision = Precision::Fp32;     // of the lighting arithmetic
  bool aov = false;                          // also the normal, depth and each term as layers
};

struct RenderResult {
  Image image;                  // R, G, B, A (coverage) [+ AOV layers], row 0 at the top
  Camera camera;                // the camera used
  double gpu_draw_ms = 0.0;     // timestamp queries around the draws
  int pipelines_created = 0;
  double pipeline_creation_ms = 0.0;
  std::vector<std::string> notes;  // e.g. "no camera in the scene: ..."
};

// 1024 wide; the height follows the camera's aspectRatio when it has one, else 768.
void default_image_size(const Scene& scene, int camera_index, int& width, int& height);
// The camera a render uses: `index` (or the first) of the scene's, else one framing the bounds.
Camera choose_camera(const Scene& scene, int index, double viewport_aspect, std::vector<std::string>* notes);

struct FrameRendererOptions {
  // Render into a linear, mapped colour image and read it in place when the
  // device supports that (lavapipe does); false: copy through a buffer.
  bool in_place_readback = true;
};

class FrameRenderer {
 public:
  explicit FrameRenderer(const vk::Context& ctx, const FrameRendererOptions& options = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  RenderResult render(const Scene& scene, const RenderSettings& settings);

 private:
  const vk::Context& ctx_;
  bool in_place_readback_;
  std::unique_ptr<PipelineSet> pipelines_;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;
};

}  // namespace vkphong
