// Where Phong's fragment stage takes its point and spot lights from per-tile
// lists (frame/light_tiles.h, shaders/tiled_lights.glsl), and the two buffers
// it reads them from. It applies past the baked light count (the baked path is
// cheaper and exact), with at least one point or spot light, at most
// gpu::kMaxTiledLights lights, and materials whose terms have a bound
// (material_bound()); elsewhere nothing changes (the buffers still bind, as
// the shaders declare them).
#pragma once

#include <vulkan/vulkan.h>

#include "frame/light_tiles.h"
#include "shading/render_settings.h"
#include "shading/pipeline_variant.h"
#include "vk/buffer.h"

namespace vkphong {
namespace vk { class Context; }
class GpuScene;

class TiledLighting {
 public:
  TiledLighting(const vk::Context& ctx, const Scene& scene, const GpuScene& gpu_scene, const ShaderFeatures& features,
                const RenderSettings& settings, const gpu::FrameConstants& constants, double znear, int width,
                int height);

  bool applies() const { return applies_; }
  // The tile columns and the list of every light, in FrameConstants::options.zw.
  void set_options(gpu::FrameConstants& constants) const;
  // Sets kTiledLights (and kLaneLoads) on a Phong variant where this applies.
  void specialise(PipelineVariant& v) const;
  const LightTileGrid& grid() const { return grid_; }
  VkBuffer lights() const { return lights_.handle(); }  // kBindingTiledLights, kMaxTiledLights lights
  VkBuffer bits() const { return bits_.handle(); }      // kBindingLightTiles

 private:
  bool applies_ = false, lane_loads_ = false;
  LightTileGrid grid_;
  vk::Buffer lights_, bits_;
};

}  // namespace vkphong
