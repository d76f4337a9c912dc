// The reduced-normals shading model ("normals at alternate pixels", the
// lecture's "reducción de número de normales"): the ReducedNormals draws fill a
// full-resolution G-buffer (shaders/reduced_normals_gbuffer.frag), a compute
// pass lights a lattice of pixels with shade() and a second one fills the rest
// from lit neighbours on the same surface, lighting a pixel itself where the
// edge test fails. Method, edge test and measurements:
// docs/shading-reduced-normals.md.
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "shading/pipeline_variant.h"
#include "vk/buffer.h"
#include "vk/handle.h"
#include "vk/image.h"

namespace vkphong {
namespace vk { class Context; }

// The edge test's thresholds (docs/shading-reduced-normals.md says why these).
inline constexpr float kReducedNormalsMinCos = 0.94f;     // neighbour normals within ~20 degrees
inline constexpr float kReducedNormalsMaxDepthGap = 0.01f;  // interpolated depth within 1% of the pixel's
// Neighbour colours (COLOR_0 x texel) within 1% of the pixel's, per channel:
// the interpolation carries lighting, not texture, across pixels; a texel edge
// is lit per pixel like a material edge.
inline constexpr float kReducedNormalsMaxColourGap = 0.01f;

// Set 1 of the compute passes, the pass's own (shaders/reduced_normals.glsl
// numbers it as literals; tests/descriptor_bindings_test.cpp compares).
inline constexpr uint32_t kReducedNormalsParamsBinding = 0;    // ParamsBlock: a uniform buffer
inline constexpr uint32_t kReducedNormalsCountersBinding = 1;  // CounterBlock: a storage buffer
inline constexpr uint32_t kReducedNormalsGBufferBinding = 2;   // g_position, then the G-buffer's others: storage images
inline constexpr uint32_t kReducedNormalsOutputBinding = 5;    // out_color, then the AOVs: storage images

// Counts of the last frame's off-lattice covered pixels.
struct ReducedNormalsCounts {
  uint64_t interpolated = 0;  // filled from lit neighbours
  uint64_t fallback = 0;      // lit themselves: no neighbour pair passed the edge test
};

class ReducedNormalsPass {
 public:
  // The set-0 buffers shade() reads (frame constants, lights, materials).
  struct Buffers {
    VkBuffer frame, lights, materials, environment;
  };
  // `outputs`: the frame's colour attachments (beauty, + AOVs), created with STORAGE usage.
  ReducedNormalsPass(const vk::Context& ctx, const Specialization& specialization, Precision precision, bool aov,
                     int width, int height, int step, const Buffers& buffers, const std::vector<vk::Image>& outputs);

  // Whether `format` images can be storage images with this tiling (the outputs' usage).
  static bool storage_supported(const vk::Context& ctx, VkFormat format, bool linear);

  // Begins rendering into the G-buffer, clearing it and `depth` (the frame's
  // shared depth buffer); the caller then draws the ReducedNormals draws with
  // the G-buffer pipeline and calls light().
  void begin_gbuffer(VkCommandBuffer cmd, const vk::Image& depth) const;
  // Ends the G-buffer rendering, lights the lattice, fills the rest, and leaves
  // `outputs` in COLOR_ATTACHMENT_OPTIMAL and `depth` ready for the forward
  // draws, which must load (not clear) both.
  void light(VkCommandBuffer cmd, const std::vector<vk::Image>& outputs, const vk::Image& depth) const;

  ReducedNormalsCounts counts() const;  // after the frame's fence

 private:
  // The two sets' layouts, the pipeline layout, the pool and the sets, written.
  void create_sets(const Buffers& buffers, const std::vector<vk::Image>& outputs);
  void write_sets(const Buffers& buffers, const std::vector<vk::Image>& outputs) const;
  void create_pipelines(const Specialization& specialization, Precision precision, bool aov);

  const vk::Context& ctx_;
  int width_, height_, step_;
  std::vector<vk::Image> gbuffer_;
  vk::Buffer params_, counters_;
  vk::UniqueDescriptorSetLayout set_layouts_[2];
  vk::UniquePipelineLayout layout_;
  vk::UniquePipeline lattice_, fill_;
  vk::UniqueDescriptorPool pool_;  // owns sets_
  VkDescriptorSet sets_[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
};

}  // namespace vkphong
