// The scene's textures on the device: one sampled image per glTF texture
// (VK_FORMAT_R8G8B8A8_SRGB, so shaders read linear values, or UNORM for
// linear data; with a *_MIPMAP_* minFilter a full mip chain made on the CPU,
// frame/mip_chain.h) with its glTF sampler, plus a 1x1 white texture that
// untextured draws bind (set kSetTexture), so every descriptor is valid.
//
// Where the device can sample a linear-tiled, host-visible image (lavapipe:
// its device memory is host memory), each level is written straight into the
// image's memory: no staging buffer, no copy of a level on the host, and the
// image is the same (tests/texture_upload_test.cpp). Elsewhere the levels go
// through one staging buffer per texture. Either way the chain of every level
// is made into that memory, on every hardware thread; through staging, a few
// textures at a time (one per hardware thread), so the host holds at most
// that many textures' staging memory. A texture still encoded
// (Texture::encoded) is decoded there too, an RGBA8 one straight into its
// level 0 when that memory is host-cached; a corrupt one is an Error naming it.
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "frame/mip_chain.h"
#include "frame/texel_uses.h"
#include "scene/scene.h"
#include "vk/handle.h"

namespace vkphong {
namespace vk { class Context; }

class GpuTextures {
 public:
  // `uses`: per texture, what the draws read of it (frame/texel_uses.h), which
  // picks its format (R8 or R8G8 for one or two channels of linear data) and
  // leaves out the textures nothing reads; empty: every texture, in RGBA8.
  // `in_place` false: through staging buffers even where the device could
  // sample linear images (tests compare the two).
  GpuTextures(const vk::Context& ctx, const std::vector<Texture>& textures, const std::vector<TexelUse>& uses = {},
              bool in_place = true);
  // The same, taking the texels: each texture's `rgba` is freed (left empty)
  // as soon as its levels are on the device, and the freed memory is given
  // back to the system, so a texture-heavy file never holds its decoded
  // images beside their device copies (docs/performance.md, "Textured models").
  struct TakeTexels {};
  GpuTextures(const vk::Context& ctx, std::vector<Texture>& textures, const std::vector<TexelUse>& uses, TakeTexels);
  GpuTextures(const GpuTextures&) = delete;
  GpuTextures& operator=(const GpuTextures&) = delete;

  // The scene's textures by index, then the white one (last).
  const std::vector<VkDescriptorImageInfo>& descriptors() const { return descriptors_; }
  // Whether texture i's levels were written in place (linear tiling), and its
  // image's format (VK_FORMAT_UNDEFINED: not uploaded), for tests.
  bool written_in_place(size_t i) const { return in_place_[i]; }
  VkFormat format(size_t i) const { return formats_[i]; }

 private:
  struct Entry {  // destroyed in reverse: sampler, view, image, then its memory
    vk::UniqueMemory memory;
    vk::UniqueRawImage image;
    vk::UniqueImageView view;
    vk::UniqueSampler sampler;
  };
  struct Upload;  // one texture on its way: gpu_textures.cpp
  // `take`: the same vector as `textures`, whose texels are freed once uploaded; null: kept.
  void upload_all(const vk::Context& ctx, const std::vector<Texture>& textures, const std::vector<TexelUse>& uses,
                  std::vector<Texture>* take, bool in_place);
  Upload begin_upload(const vk::Context& ctx, const Texture& t, TexelUse use, bool linear);
  // Writes every level of uploads[k] (texture first + k, or `white` past the
  // scene's) on every hardware thread; frees each texture's texels when `take`.
  static void write_group(const std::vector<Texture>& textures, const Texture& white, size_t first,
                          std::vector<Upload>& uploads, std::vector<Texture>* take);
  static void write_levels(const Texture& t, Upload& u);  // level 0 (decoded first if encoded), then the chain
  static void record_upload(VkCommandBuffer cmd, const Upload& u);  // layouts (and the staged copy)
  void finish(const Texture& t, Upload& u);

  VkDevice device_;
  std::vector<Entry> entries_;  // the scene's, then the white texture
  std::vector<bool> in_place_;
  std::vector<VkFormat> formats_;
  std::vector<VkDescriptorImageInfo> descriptors_;
};

}  // namespace vkphong
