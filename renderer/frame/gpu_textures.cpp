#include "frame/gpu_textures.h"

#include <algorithm>
#include <cstring>
#include <thread>

#include "frame/mip_chain.h"
#include "frame/sampled_levels.h"
#include "util/parallel.h"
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

GpuTextures::GpuTextures(const vk::Context& ctx, const std::vector<Texture>& textures,
                         const std::vector<uint32_t>& finest)
    : device_(ctx.device()) {
  // The mip chains are the CPU's work: made on every hardware thread, a batch of as many
  // textures as there are threads at a time, each batch uploaded (in order) and its chains
  // freed before the next is made. All chains at once would hold a third of every texture's
  // bytes on the host beside the device's copy (lavapipe's device memory is host memory too).
  const size_t batch = std::max(1u, std::thread::hardware_concurrency());
  for (size_t first = 0; first < textures.size(); first += batch) {
    const size_t count = std::min(batch, textures.size() - first);
    std::vector<std::vector<MipLevel>> chains(count);
    const auto errors = parallel_for(count, [&](size_t i) {
      const Texture& t = textures[first + i];
      if (uses_mipmaps(t.min_filter)) chains[i] = mip_chain(t.width, t.height, t.rgba, t.srgb);
    });
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    for (size_t i = 0; i < count; ++i) {
      const Texture& t = textures[first + i];
      const uint32_t levels = 1 + uint32_t(chains[i].size());
      const uint32_t dropped =
          first + i < finest.size() ? droppable_levels(t.width, t.height, levels, finest[first + i]) : 0;
      entries_.push_back(upload(ctx, t, chains[i], dropped));
      chains[i] = {};
    }
  }
  Texture white;
  white.rgba = {255, 255, 255, 255};
  white.min_filter = kNearest;
  white.mag_filter = kNearest;
  entries_.push_back(upload(ctx, white, {}, 0));
  for (const Entry& e : entries_) descriptors_.push_back({e.sampler, e.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

GpuTextures::Entry GpuTextures::upload(const vk::Context& ctx, const Texture& t, const std::vector<MipLevel>& chain,
                                       uint32_t dropped) {
  // Colour textures are sRGB-encoded: the SRGB format makes the sampler
  // decode before it filters. Data textures (srgb false) are linear UNORM.
  const VkFormat format = t.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
  // The mip chain is made on the CPU (frame/mip_chain.h: linear-space
  // averages, exact weights for odd sizes), not with vkCmdBlitImage: a 2:1
  // linear blit drops texels of odd-sized levels, and lavapipe's sRGB blit
  // rounds the average a code off (measured: 0.4962 for 0.5029).
  const uint32_t levels = 1 + uint32_t(chain.size()) - dropped;
  // The kept base: the texture itself, or the finest level sampled.
  const int base_width = dropped ? chain[dropped - 1].width : t.width;
  const int base_height = dropped ? chain[dropped - 1].height : t.height;

  Entry e;
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = format;
  ici.extent = {uint32_t(base_width), uint32_t(base_height), 1};
  ici.mipLevels = levels;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ici.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device_, &ici, nullptr, e.image.put({device_})));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, e.image, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VK_CHECK(vkAllocateMemory(device_, &mai, nullptr, e.memory.put({device_})));
  VK_CHECK(vkBindImageMemory(device_, e.image, e.memory, 0));

  // Every level in one staging buffer, one copy region each (RGBA8 levels
  // keep the 4-byte offset alignment a copy needs).
  size_t bytes = dropped ? 0 : t.rgba.size();
  for (size_t j = std::max<size_t>(dropped, 1); j <= chain.size(); ++j) bytes += chain[j - 1].rgba.size();
  vk::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::vector<VkBufferImageCopy> regions;
  size_t offset = 0;
  auto add = [&](uint32_t level, int w, int h, const std::vector<uint8_t>& rgba) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped()) + offset, rgba.data(), rgba.size());
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.imageExtent = {uint32_t(w), uint32_t(h), 1};
    regions.push_back(region);
    offset += rgba.size();
  };
  if (!dropped) add(0, t.width, t.height, t.rgba);
  for (size_t j = std::max<size_t>(dropped, 1); j <= chain.size(); ++j)  // full level j is chain[j - 1]
    add(uint32_t(j - dropped), chain[j - 1].width, chain[j - 1].height, chain[j - 1].rgba);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1}, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                      VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdCopyBufferToImage(cmd, staging.handle(), e.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           uint32_t(regions.size()), regions.data());
    vk::image_barrier(cmd, e.image, {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1},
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
