// The scene's textures on the device: one sampled image per glTF texture
// (VK_FORMAT_R8G8B8A8_SRGB, so shaders read linear values, or UNORM for
// linear data; with a *_MIPMAP_* minFilter a full mip chain made on the CPU,
// frame/mip_chain.h) with its glTF sampler, plus a 1x1 white texture that
// untextured draws bind (set kSetTexture), so every descriptor is valid.
// Levels finer than the frame can sample (frame/sampled_levels.h) are made on
// the host but neither uploaded nor kept: the image starts at the finest level
// sampled.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "frame/mip_chain.h"
#include "scene/scene.h"
#include "vk/handle.h"

namespace vkphong {
namespace vk { class Context; }

class GpuTextures {
 public:
  // `finest`: per texture, the finest level a frame samples (finest_sampled_levels);
  // empty: every level of every texture.
  GpuTextures(const vk::Context& ctx, const std::vector<Texture>& textures, const std::vector<uint32_t>& finest = {});
  GpuTextures(const GpuTextures&) = delete;
  GpuTextures& operator=(const GpuTextures&) = delete;

  // The scene's textures by index, then the white one (last).
  const std::vector<VkDescriptorImageInfo>& descriptors() const { return descriptors_; }

 private:
  struct Entry {  // destroyed in reverse: sampler, view, image, then its memory
    vk::UniqueMemory memory;
    vk::UniqueRawImage image;
    vk::UniqueImageView view;
    vk::UniqueSampler sampler;
  };
  // `chain`: levels 1.. of t (empty without mipmaps), made beforehand for every texture at once;
  // `dropped` of its finest levels (0: the base too) are not uploaded.
  Entry upload(const vk::Context& ctx, const Texture& t, const std::vector<MipLevel>& chain, uint32_t dropped);

  VkDevice device_;
  std::vector<Entry> entries_;  // the scene's, then the white texture
  std::vector<VkDescriptorImageInfo> descriptors_;
};

}  // namespace vkphong
