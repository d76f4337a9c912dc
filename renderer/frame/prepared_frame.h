// One scene drawn with one set of settings, with every GPU resource ready:
// vertex streams, pipelines, attachments and a recorded command buffer, so the
// same frame can be submitted again and again (the bench) or once (render).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "frame/frame_counts.h"
#include "frame/render_target.h"
#include "image/image.h"
#include "scene/scene.h"
#include "shading/attachments.h"
#include "shading/render_settings.h"
#include "vk/buffer.h"
#include "vk/handle.h"
#include "vk/image.h"

namespace vkphong {
namespace vk { class Context; }
class DrawPipelines;
class EnvironmentPass;
class GpuScene;
class GpuTextures;
class PipelineSet;
class ReducedNormalsPass;
class TiledLighting;

// One submitted frame: timestamps around everything the frame does (its clears
// and draws), the CPU time from submit to fence, and the exact
// pipeline-statistics counts.
struct FrameStats : FrameCounts {
  double gpu_ms = 0.0;
  double cpu_ms = 0.0;
};

class PreparedFrame {
 public:
  // `pipelines` render settings.color_format with settings.samples (FrameRenderer::pipelines_for).
  // `textures`: the scene's, kept from an earlier frame of the same source (GpuScene).
  PreparedFrame(const vk::Context& ctx, PipelineSet& pipelines, const Scene& scene, const RenderSettings& settings,
                const Camera& camera, int width, int height, bool in_place_readback,
                std::shared_ptr<const GpuTextures> textures = nullptr);
  ~PreparedFrame();  // out of line: GpuScene and ReducedNormalsPass are incomplete here
  PreparedFrame(const PreparedFrame&) = delete;
  PreparedFrame& operator=(const PreparedFrame&) = delete;

  FrameStats draw();          // submit, wait, read the queries
  // The attachments of the last draw, as floats. RGBA16F: fails (ErrorKind::Input)
  // if any value reached 65504 or is not finite, rather than return such an image.
  Image read_image() const;
  ColorFormat color_format() const { return color_format_; }
  int samples() const { return int(samples_); }
  // Bytes the attachments take, written once per frame: colour (single-sample,
  // plus the MSAA images) and depth (per sample).
  double attachment_bytes() const;
  // What each frame clears and renders (render_area.h): the whole image unless
  // RenderSettings::bounded_render_area found a smaller one.
  VkRect2D render_area() const { return render_area_; }
  // How `model`'s lighting stage gets its per-draw lighting values in this
  // frame (SceneRequirements::per_draw_values; the bench JSON reports it).
  const char* per_draw_values(ShadingModel model) const { return per_draw_values_[int(model)]; }
  // Device time of the environment's prefilter passes (ms, timestamps; 0 without an environment).
  double environment_prefilter_ms() const;
  // The scene's textures on the device, for a later frame of the same source to keep.
  std::shared_ptr<const GpuTextures> textures() const;

 private:
  void create_descriptors(VkDescriptorSetLayout set_layout, VkDescriptorSetLayout texture_set_layout);
  void create_queries();
  void read_queries(FrameStats& stats) const;  // of the frame draw() waited for
  // Once, before the first frame: every colour image into the layout it keeps
  // between frames, and cleared where the frames' render area does not reach.
  void prepare_attachments();
  // The frame's clears of the render area, inside the timestamps (outside the
  // render pass where that is cheaper); returns the colour and depth load ops.
  std::pair<VkAttachmentLoadOp, VkAttachmentLoadOp> record_clears(VkCommandBuffer cmd) const;
  // Each draw with its pipeline; BLEND draws go last, sorted back to front from `eye`.
  void record(VkPipelineLayout layout, const DrawPipelines& pipelines, const glm::dvec3& eye);
  void record_deferred_start(VkCommandBuffer cmd) const;
  void begin_forward_rendering(VkCommandBuffer cmd, VkAttachmentLoadOp color_op, VkAttachmentLoadOp depth_op) const;
  void record_readback(VkCommandBuffer cmd) const;

  const vk::Context& ctx_;
  int width_, height_;
  bool in_place_readback_;
  ColorFormat color_format_;
  AttachmentLayout attachments_;  // of colors_ (and msaa_colors_): the beauty's planes, its RGBA, or the AOV layers
  VkSampleCountFlagBits samples_;
  std::unique_ptr<GpuScene> gpu_scene_;
  std::unique_ptr<EnvironmentPass> environment_;  // the environment light's buffer (binding kBindingEnvironment)
  std::unique_ptr<ReducedNormalsPass> reduced_;
  std::unique_ptr<TiledLighting> tiled_;  // Phong's per-tile light lists (bindings kBindingTiledLights, kBindingLightTiles)  // when a draw is opaque/MASK reduced-normals
  std::optional<ShadingModel> deferred_model_;    // the model (LightingStage::Deferred) reduced_ lights
  std::array<const char*, kShadingModelCount> per_draw_values_{};
  std::vector<VkDescriptorSet> texture_sets_;  // set 1 per distinct combination of material maps
  std::vector<std::array<int, kMapSlotCount>> materials_maps_;  // per material: its texture per map slot, -1 for none
  std::vector<uint32_t> material_set_;         // per material: its index in texture_sets_
  vk::Buffer frame_constants_;
  std::vector<vk::Image> colors_;       // single-sample: what is read back (the MSAA resolve targets)
  std::vector<vk::Image> msaa_colors_;  // samples_ > 1 only: drawn into, resolved into colors_
  vk::Image depth_;                     // samples_ per pixel
  std::vector<vk::Buffer> readbacks_;
  // Per drawn colour image (msaa_colors_, else colors_): its memory as a
  // buffer, for the fill-based clear (empty where the image is not linear).
  std::vector<vk::ImageMemoryAlias> fill_aliases_;
  VkRect2D render_area_{};
  vk::UniqueDescriptorPool descriptor_pool_;  // owns set_ and texture_sets_
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  vk::UniqueQueryPool timestamps_, statistics_;
  vk::UniqueCommandBuffer cmd_;
  vk::UniqueFence fence_;
};

}  // namespace vkphong
