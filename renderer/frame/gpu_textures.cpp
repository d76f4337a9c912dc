#include "frame/gpu_textures.h"

#include <algorithm>
#include <cstring>

#include "shaders/gpu_types.h"
#include "util/error.h"
#include "vk/buffer.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

// glTF sampler enums (OpenGL's values).
constexpr int kNearest = 9728, kLinear = 9729, kNearestMipmapNearest = 9984, kLinearMipmapNearest = 9985,
              kNearestMipmapLinear = 9986;
constexpr int kClampToEdge = 33071, kMirroredRepeat = 33648;

VkSamplerAddressMode address_mode(int wrap) {
  if (wrap == kClampToEdge) return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  if (wrap == kMirroredRepeat) return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

bool uses_mipmaps(int min_filter) { return min_filter != kNearest && min_filter != kLinear; }

}  // namespace

GpuTextures::GpuTextures(const vk::Context& ctx, const std::vector<Texture>& textures) : device_(ctx.device()) {
  for (const Texture& t : textures) entries_.push_back(upload(ctx, t));
  Texture white;
  white.rgba = {255, 255, 255, 255};
  white.min_filter = kNearest;
  white.mag_filter = kNearest;
  entries_.push_back(upload(ctx, white));
  for (const Entry& e : entries_) descriptors_.push_back({e.sampler, e.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

GpuTextures::Entry GpuTextures::upload(const vk::Context& ctx, const Texture& t) {
  constexpr VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;  // glTF base colour textures are sRGB-encoded
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &props);
  const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  const bool can_blit = (props.optimalTilingFeatures & blit) == blit;
  uint32_t levels = 1;
  if (uses_mipmaps(t.min_filter) && can_blit)
    while ((std::max(t.width, t.height) >> levels) > 0) ++levels;

  Entry e;
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {uint32_t(t.width), uint32_t(t.height), 1};
  ici.mipLevels = levels;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device_, &ici, nullptr, e.image.put({device_})));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, e.image, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VK_CHECK(vkAllocateMemory(device_, &mai, nullptr, e.memory.put({device_})));
  VK_CHECK(vkBindImageMemory(device_, e.image, e.memory, 0));

  vk::Buffer staging(ctx, t.rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.mapped(), t.rgba.data(), t.rgba.size());
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1}, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(t.width), uint32_t(t.height), 1};
    vkCmdCopyBufferToImage(cmd, staging.handle(), e.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    int32_t w = t.width, h = t.height;
    for (uint32_t level = 1; level < levels; ++level) {
      vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 1, 0, 1},
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
      const int32_t nw = std::max(1, w / 2), nh = std::max(1, h / 2);
      VkImageBlit b{};
      b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
      b.srcOffsets[1] = {w, h, 1};
      b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
      b.dstOffsets[1] = {nw, nh, 1};
      vkCmdBlitImage(cmd, e.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, e.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     1, &b, VK_FILTER_LINEAR);
      vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 1, 0, 1},
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
      w = nw;
      h = nh;
    }
    vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, levels - 1, 1, 0, 1},
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  });

  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = e.image;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = format;
  vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  VK_CHECK(vkCreateImageView(device_, &vci, nullptr, e.view.put({device_})));

  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = t.mag_filter == kNearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  const bool min_nearest = t.min_filter == kNearest || t.min_filter == kNearestMipmapNearest ||
                           t.min_filter == kNearestMipmapLinear;
  sci.minFilter = min_nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  sci.mipmapMode = (t.min_filter == kNearestMipmapNearest || t.min_filter == kLinearMipmapNearest)
                       ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                       : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sci.addressModeU = address_mode(t.wrap_s);
  sci.addressModeV = address_mode(t.wrap_t);
  sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sci.minLod = 0.0f;
  sci.maxLod = float(levels - 1);  // NEAREST and LINEAR min filters: the base level only
  VK_CHECK(vkCreateSampler(device_, &sci, nullptr, e.sampler.put({device_})));
  return e;
}

}  // namespace vkphong
