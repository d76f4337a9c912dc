#include "frame/gpu_textures.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "frame/mip_chain.h"
#include "scene/gltf_messages.h"
#include "scene/image_decode.h"
#include "util/parallel.h"
#include "util/error.h"
#include "vk/buffer.h"
#include "vk/barrier.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

// glTF sampler enums (OpenGL's values).
constexpr int kTexNearest = 9728, kTexNearestMipmapNearest = 9984, kTexLinearMipmapNearest = 9985,
              kTexNearestMipmapLinear = 9986, kTexLinear = 9729;
constexpr int kTexClampToEdge = 33071, kTexMirroredRepeat = 33648;

VkSamplerAddressMode address_mode(int wrap) {
  if (wrap == kTexClampToEdge) return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  if (wrap == kTexMirroredRepeat) return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

bool uses_mipmaps(int min_filter) { return min_filter != kTexNearest && min_filter != kTexLinear; }

// Colour textures are sRGB-encoded: the SRGB format makes the sampler decode
// before it filters. Data textures (srgb false) are linear UNORM, in one or
// two channels where the draws read no more (texel_uses.h).
VkFormat texture_format(const Texture& t, TexelUse use) {
  if (use == TexelUse::Red) return VK_FORMAT_R8_UNORM;
  if (use == TexelUse::GreenBlue) return VK_FORMAT_R8G8_UNORM;
  return t.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

// The RGBA channels an image of `use` stores, in its channel order.
std::vector<int> stored_channels(TexelUse use) {
  if (use == TexelUse::Red) return {0};
  if (use == TexelUse::GreenBlue) return {1, 2};
  return {0, 1, 2, 3};
}

// GreenBlue's image holds G and B in R and G: the view puts them back where the shader reads them.
VkComponentMapping texel_swizzle(TexelUse use) {
  if (use == TexelUse::GreenBlue)
    return {VK_COMPONENT_SWIZZLE_ZERO, VK_COMPONENT_SWIZZLE_R, VK_COMPONENT_SWIZZLE_G, VK_COMPONENT_SWIZZLE_ONE};
  return {};  // identity
}

// Level 0: the RGBA8 texels' `stored` channels, row by row into `out`.
void write_base_level(const Texture& t, const uint8_t* rgba, const std::vector<int>& stored, const MipLevelView& out) {
  const size_t row_bytes = size_t(t.width) * 4;
  for (int y = 0; y < t.height; ++y) {
    const uint8_t* src = rgba + size_t(y) * row_bytes;
    uint8_t* dst = out.data + size_t(y) * out.row_pitch;
    if (stored.size() == 4) {
      std::memcpy(dst, src, row_bytes);
      continue;
    }
    for (size_t i = 0; i < row_bytes; i += 4)
      for (int c : stored) *dst++ = src[i + size_t(c)];
  }
}

// t.encoded's RGBA8 texels, decoded into `out` (rows `row_pitch` apart): an
// Error naming the image when they cannot be (the load read only its header).
void decode_encoded(const Texture& t, uint8_t* out, size_t row_pitch) {
  const EncodedTexels& e = *t.encoded;
  try {
    decode_image_to(e.bytes.data(), e.bytes.size(), e.max_pixels, [&](int w, int h, size_t& pitch) {
      if (w != t.width || h != t.height) fail(ErrorKind::Input, "its size is not the one its header gave");
      pitch = row_pitch;
      return out;
    });
  } catch (const Error& err) {
    fail(err.kind(), one_line(e.where + ": " + err.what()));
  }
}

uint32_t texture_levels(const Texture& t) { return uses_mipmaps(t.min_filter) ? full_mip_levels(t.width, t.height) : 1; }

// Whether a linear-tiled image of t's format, size and levels can be sampled here.
bool linear_sampling_supported(const vk::Context& ctx, const Texture& t, TexelUse use) {
  VkFormatProperties fp;
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), texture_format(t, use), &fp);
  const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  if ((fp.linearTilingFeatures & need) != need) return false;
  VkImageFormatProperties ip;
  if (vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device(), texture_format(t, use), VK_IMAGE_TYPE_2D,
                                               VK_IMAGE_TILING_LINEAR, VK_IMAGE_USAGE_SAMPLED_BIT, 0, &ip) != VK_SUCCESS)
    return false;
  return ip.maxMipLevels >= texture_levels(t) && ip.maxExtent.width >= uint32_t(t.width) &&
         ip.maxExtent.height >= uint32_t(t.height);
}

// A host-visible, coherent memory type among `bits` (device-local preferred), if any.
std::optional<uint32_t> host_coherent_type(const vk::Context& ctx, uint32_t bits) {
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &mp);
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  std::optional<uint32_t> found;
  for (uint32_t i = 0; i < mp.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags f = mp.memoryTypes[i].propertyFlags;
    if (!(bits & (1u << i)) || (f & host) != host) continue;
    if (f & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) return i;
    if (!found) found = i;
  }
  return found;
}

// Gives freed texels back to the system: vkphong's malloc tunables
// (cli/main.cpp) keep freed memory in the heap for the next frame, and a
// decoder thread's arena is never reused by the uploads on this thread.
void return_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace

struct GpuTextures::Upload {
  Entry entry;
  TexelUse use = TexelUse::All;
  uint32_t levels = 1;
  bool linear = false;
  void* mapped = nullptr;                  // linear: the image's memory
  bool host_cached = false;                // linear: that memory is cached, so read back at memory speed
  vk::Buffer staging;                      // otherwise: every level, one copy region each
  std::vector<MipLevelView> views;         // level 0 .. levels - 1, in that memory
  std::vector<VkBufferImageCopy> regions;  // staging's
};

GpuTextures::GpuTextures(const vk::Context& ctx, const std::vector<Texture>& textures, const std::vector<TexelUse>& uses,
                         bool in_place)
    : device_(ctx.device()) {
  upload_all(ctx, textures, uses, nullptr, in_place);
}

GpuTextures::GpuTextures(const vk::Context& ctx, std::vector<Texture>& textures, const std::vector<TexelUse>& uses,
                         TakeTexels)
    : device_(ctx.device()) {
  upload_all(ctx, textures, uses, &textures, true);
}

namespace {
// What an absent map binds: one white texel, sampled nearest.
Texture one_white_texel() {
  Texture white;
  white.rgba = {255, 255, 255, 255};
  white.min_filter = kTexNearest;
  white.mag_filter = kTexNearest;
  return white;
}
}  // namespace

void GpuTextures::upload_all(const vk::Context& ctx, const std::vector<Texture>& textures,
                             const std::vector<TexelUse>& uses, std::vector<Texture>* take, bool in_place) {
  // The mip chain is made on the CPU (frame/mip_chain.h: linear-space
  // averages, exact weights for odd sizes), not with vkCmdBlitImage: a 2:1
  // linear blit drops texels of odd-sized levels, and lavapipe's sRGB blit
  // rounds the average a code off (measured: 0.4962 for 0.5029).
  // The levels are the CPU's work, on every hardware thread: a group of
  // textures is written at a time, each into its own upload memory, and
  // submitted (in order) before the next group begins. A texture written in
  // place holds no host memory beside its device copy, so any number join a
  // group (on lavapipe: one group, no core waiting for a batch's slowest);
  // through staging buffers, as many as there are hardware threads.
  const Texture white = one_white_texel();
  const size_t count = textures.size() + 1;
  auto texture = [&](size_t i) -> const Texture& { return i < textures.size() ? textures[i] : white; };
  auto use_of = [&](size_t i) {
    if (i < textures.size() && textures[i].same_as >= 0) return TexelUse::None;  // no texels: the draws read same_as
    return i < uses.size() && i < textures.size() ? uses[i] : TexelUse::All;
  };
  const size_t max_staged = std::max(1u, std::thread::hardware_concurrency());
  for (size_t first = 0; first < count;) {
    std::vector<Upload> uploads;
    for (size_t staged = 0; first + uploads.size() < count && staged < max_staged;) {
      const size_t i = first + uploads.size();
      const Texture& t = texture(i);
      const TexelUse use = use_of(i);
      if (use != TexelUse::None &&
          (t.width <= 0 || t.height <= 0 ||
           (!t.encoded && t.rgba.size() != size_t(t.width) * size_t(t.height) * 4)))
        throw std::logic_error("GpuTextures: " + t.name + " has no texels (taken by an earlier upload?)");
      uploads.push_back(use == TexelUse::None ? Upload{}
                                              : begin_upload(ctx, t, use, in_place && linear_sampling_supported(ctx, t, use)));
      uploads.back().use = use;
      staged += use != TexelUse::None && !uploads.back().linear;
    }
    const size_t n = uploads.size();
    write_group(textures, white, first, uploads, take);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      for (const Upload& u : uploads) record_upload(cmd, u);
    });
    for (size_t i = 0; i < n; ++i) {
      const bool uploaded = uploads[i].use != TexelUse::None;
      if (uploaded) finish(texture(first + i), uploads[i]);
      in_place_.push_back(uploads[i].linear);
      formats_.push_back(uploaded ? texture_format(texture(first + i), uploads[i].use) : VK_FORMAT_UNDEFINED);
      entries_.push_back(std::move(uploads[i].entry));
    }
    uploads.clear();  // the staging buffers
    if (take) return_freed_memory();
    first += n;
  }
  const Entry& blank = entries_.back();  // the white texture: also what a texture no draw reads binds
  for (const Entry& e : entries_) {
    const Entry& bound = e.view ? e : blank;
    descriptors_.push_back({bound.sampler, bound.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
  }
}

void GpuTextures::write_group(const std::vector<Texture>& textures, const Texture& white, size_t first,
                              std::vector<Upload>& uploads, std::vector<Texture>* take) {
  auto texture = [&](size_t i) -> const Texture& { return i < textures.size() ? textures[i] : white; };
  // Largest first: the threads take the next job as they finish one, so the
  // last jobs, the small ones, leave no core idle for long.
  std::vector<size_t> order(uploads.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto texels = [&](size_t k) {
    return uploads[k].use == TexelUse::None ? 0 : size_t(texture(first + k).width) * size_t(texture(first + k).height);
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return texels(a) > texels(b); });
  const auto errors = parallel_for(order.size(), [&](size_t k) {
    const size_t i = order[k];
    if (uploads[i].use != TexelUse::None) write_levels(texture(first + i), uploads[i]);
    if (take && first + i < textures.size()) {
      std::vector<uint8_t>().swap((*take)[first + i].rgba);
      (*take)[first + i].encoded = nullptr;
    }
  });
  std::vector<std::exception_ptr> by_index(order.size());  // the first failing texture's, as a loop would raise
  for (size_t k = 0; k < order.size(); ++k) by_index[order[k]] = errors[k];
  for (const std::exception_ptr& e : by_index)
    if (e) std::rethrow_exception(e);
}

void GpuTextures::write_levels(const Texture& t, Upload& u) {
  const std::vector<int> stored = stored_channels(u.use);
  const uint8_t* rgba = t.rgba.data();
  std::unique_ptr<uint8_t[]> decoded;  // not value-initialised: the decoder writes every byte
  if (t.rgba.empty() && t.encoded) {
    if (stored.size() == 4 && u.host_cached) {
      // Straight into level 0, each page touched once; the chain reads it there.
      decode_encoded(t, u.views[0].data, u.views[0].row_pitch);
      if (u.levels > 1)
        mip_chain_into(t.width, t.height, u.views[0].data, t.srgb,
                       std::vector<MipLevelView>(u.views.begin() + 1, u.views.end()), stored, u.views[0].row_pitch);
      return;
    }
    // Narrowed channels or uncached memory (a staging buffer may be write-combined): decoded here.
    decoded.reset(new uint8_t[size_t(t.width) * size_t(t.height) * 4]);
    decode_encoded(t, decoded.get(), size_t(t.width) * 4);
    rgba = decoded.get();
  }
  write_base_level(t, rgba, stored, u.views[0]);
  if (u.levels > 1)
    mip_chain_into(t.width, t.height, rgba, t.srgb, std::vector<MipLevelView>(u.views.begin() + 1, u.views.end()),
                   stored);
}

void GpuTextures::record_upload(VkCommandBuffer cmd, const Upload& u) {
  if (u.use == TexelUse::None) return;
  const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, u.levels, 0, 1};
  if (u.linear) {  // written by the host before the submit: visible to it
    vk::image_barrier(cmd, u.entry.image, all, VK_IMAGE_LAYOUT_PREINITIALIZED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    return;
  }
  vk::image_barrier(cmd, u.entry.image, all, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdCopyBufferToImage(cmd, u.staging.handle(), u.entry.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         uint32_t(u.regions.size()), u.regions.data());
  vk::image_barrier(cmd, u.entry.image, all, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

GpuTextures::Upload GpuTextures::begin_upload(const vk::Context& ctx, const Texture& t, TexelUse use, bool linear) {
  Upload u;
  u.use = use;
  u.levels = texture_levels(t);
  const size_t texel_bytes = stored_channels(use).size();
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = texture_format(t, use);
  ici.extent = {uint32_t(t.width), uint32_t(t.height), 1};
  ici.mipLevels = u.levels;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = linear ? VK_IMAGE_TILING_LINEAR : VK_IMAGE_TILING_OPTIMAL;
  ici.usage = VK_IMAGE_USAGE_SAMPLED_BIT | (linear ? 0 : VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  ici.initialLayout = linear ? VK_IMAGE_LAYOUT_PREINITIALIZED : VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device_, &ici, nullptr, u.entry.image.put({device_})));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, u.entry.image, &req);
  const std::optional<uint32_t> host_type = linear ? host_coherent_type(ctx, req.memoryTypeBits) : std::nullopt;
  if (linear && !host_type) return begin_upload(ctx, t, use, false);  // not mappable here: through a staging buffer
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = host_type ? *host_type : ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VK_CHECK(vkAllocateMemory(device_, &mai, nullptr, u.entry.memory.put({device_})));
  VK_CHECK(vkBindImageMemory(device_, u.entry.image, u.entry.memory, 0));
  u.linear = linear;
  int w = t.width, h = t.height;
  if (linear) {
    VkPhysicalDeviceMemoryProperties mp;
    vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &mp);
    u.host_cached = mp.memoryTypes[mai.memoryTypeIndex].propertyFlags & VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    VK_CHECK(vkMapMemory(device_, u.entry.memory, 0, VK_WHOLE_SIZE, 0, &u.mapped));
    for (uint32_t level = 0; level < u.levels; ++level, w = std::max(1, w / 2), h = std::max(1, h / 2)) {
      const VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, level, 0};
      VkSubresourceLayout layout;
      vkGetImageSubresourceLayout(device_, u.entry.image, &sub, &layout);
      u.views.push_back({w, h, static_cast<uint8_t*>(u.mapped) + layout.offset, size_t(layout.rowPitch)});
    }
    return u;
  }
  // Every level in one staging buffer, one copy region each, each at a
  // multiple of 4 bytes (the alignment a copy may need).
  size_t bytes = 0;
  for (uint32_t level = 0; level < u.levels; ++level, w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    VkBufferImageCopy region{};
    region.bufferOffset = bytes;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    region.imageExtent = {uint32_t(w), uint32_t(h), 1};
    u.regions.push_back(region);
    bytes += (size_t(w) * size_t(h) * texel_bytes + 3) / 4 * 4;
  }
  u.staging = vk::Buffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  for (const VkBufferImageCopy& r : u.regions)
    u.views.push_back({int(r.imageExtent.width), int(r.imageExtent.height),
                       static_cast<uint8_t*>(u.staging.mapped()) + r.bufferOffset, r.imageExtent.width * texel_bytes});
  return u;
}

void GpuTextures::finish(const Texture& t, Upload& u) {
  if (u.mapped) vkUnmapMemory(device_, u.entry.memory);
  u.mapped = nullptr;
  VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vci.image = u.entry.image;
  vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vci.format = texture_format(t, u.use);
  vci.components = texel_swizzle(u.use);
  vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, u.levels, 0, 1};
  VK_CHECK(vkCreateImageView(device_, &vci, nullptr, u.entry.view.put({device_})));

  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  sci.magFilter = t.mag_filter == kTexNearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  const bool min_nearest = t.min_filter == kTexNearest || t.min_filter == kTexNearestMipmapNearest ||
                           t.min_filter == kTexNearestMipmapLinear;
  sci.minFilter = min_nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  sci.mipmapMode = (t.min_filter == kTexNearestMipmapNearest || t.min_filter == kTexLinearMipmapNearest)
                       ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                       : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  sci.addressModeU = address_mode(t.wrap_s);
  sci.addressModeV = address_mode(t.wrap_t);
  sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sci.minLod = 0.0f;
  sci.maxLod = float(u.levels - 1);  // NEAREST and LINEAR min filters: the base level only
  VK_CHECK(vkCreateSampler(device_, &sci, nullptr, u.entry.sampler.put({device_})));
}

}  // namespace vkphong
