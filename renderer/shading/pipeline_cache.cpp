#include "shading/pipeline_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include <zlib.h>

#include "image/atomic_file.h"
#include "util/error.h"
#include "util/input_file.h"
#include "vk/check.h"
#include "vk/context.h"

namespace vkphong {
namespace {

constexpr char kMagic[8] = {'V', 'K', 'P', 'H', 'P', 'C', '0', '1'};
constexpr size_t kHeaderBytes = 8 + 8 + 4;  // magic, payload size, CRC-32 of the payload
constexpr uint64_t kMaxCacheBytes = 256ull << 20;  // lavapipe's caches are a few MiB

uint32_t crc(const unsigned char* data, size_t size) {
  return uint32_t(crc32(0L, data, uInt(size)));
}

// The payload if `file` is a well-formed vkphong cache file, else why not.
std::optional<std::vector<unsigned char>> unwrap(const std::vector<unsigned char>& file, std::string* why) {
  if (file.size() < kHeaderBytes || std::memcmp(file.data(), kMagic, 8) != 0) {
    *why = "not a vkphong pipeline cache";
    return std::nullopt;
  }
  uint64_t size;
  uint32_t sum;
  std::memcpy(&size, file.data() + 8, 8);
  std::memcpy(&sum, file.data() + 16, 4);
  if (size != file.size() - kHeaderBytes) {
    *why = "truncated (" + std::to_string(file.size() - kHeaderBytes) + " of " + std::to_string(size) + " bytes)";
    return std::nullopt;
  }
  std::vector<unsigned char> payload(file.begin() + kHeaderBytes, file.end());
  if (crc(payload.data(), payload.size()) != sum) {
    *why = "corrupt (checksum mismatch)";
    return std::nullopt;
  }
  return payload;
}

}  // namespace

bool PipelineCache::matches_device(const std::vector<unsigned char>& blob, const VkPhysicalDeviceProperties& props,
                                   std::string* why) {
  // VkPipelineCacheHeaderVersionOne: headerSize, headerVersion, vendorID, deviceID, pipelineCacheUUID[16].
  if (blob.size() < 32) {
    *why = "no Vulkan cache header";
    return false;
  }
  uint32_t words[4];
  std::memcpy(words, blob.data(), 16);
  if (words[0] < 32 || words[0] > blob.size() || words[1] != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) {
    *why = "unknown Vulkan cache header";
    return false;
  }
  if (words[2] != props.vendorID || words[3] != props.deviceID ||
      std::memcmp(blob.data() + 16, props.pipelineCacheUUID, VK_UUID_SIZE) != 0) {
    *why = "made by another device or driver version";
    return false;
  }
  return true;
}

std::optional<std::string> PipelineCache::default_path(const vk::Context& ctx) {
  std::string dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) dir = std::string(xdg) + "/vkphong";
  else if (const char* home = std::getenv("HOME"); home && *home) dir = std::string(home) + "/.cache/vkphong";
  else return std::nullopt;
  static const char* hex = "0123456789abcdef";
  std::string uuid;
  for (uint8_t b : ctx.properties().pipelineCacheUUID) uuid += {hex[b >> 4], hex[b & 15]};
  return dir + "/pipelines-" + uuid + ".bin";
}

PipelineCache::PipelineCache(const vk::Context& ctx, std::optional<std::string> path, std::vector<std::string>* warnings)
    : ctx_(ctx), path_(std::move(path)) {
  std::vector<unsigned char> payload;
  if (path_ && std::filesystem::exists(std::filesystem::symlink_status(*path_))) {
    // Our own file: anything else at its name (a FIFO, a link to /dev/zero,
    // something huge) is a warning, never a hang or an allocation of its size.
    std::optional<std::string> text;
    try {
      text = read_regular_file(*path_, "pipeline cache " + *path_, kMaxCacheBytes);
    } catch (const Error& e) {
      if (warnings) warnings->push_back(std::string("pipeline cache not used: ") + e.what() + "; it will be replaced");
    }
    if (text) {  // read, even if empty: an empty cache file is a damaged one (unwrap says why)
      std::vector<unsigned char> file(text->begin(), text->end());
      std::string why;
      auto unwrapped = unwrap(file, &why);
      if (unwrapped && matches_device(*unwrapped, ctx.properties(), &why)) {
        payload = std::move(*unwrapped);
      } else if (warnings) {
        warnings->push_back("ignoring pipeline cache " + *path_ + ": " + why + "; it will be rebuilt");
      }
    }
  }
  VkPipelineCacheCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  ci.initialDataSize = payload.size();
  ci.pInitialData = payload.empty() ? nullptr : payload.data();
  VkPipelineCache cache = VK_NULL_HANDLE;  // after a failed create, the handle is undefined: not owned yet
  if (vkCreatePipelineCache(ctx.device(), &ci, nullptr, &cache) != VK_SUCCESS) {
    // The driver refused data that passed our checks: start empty.
    if (warnings) warnings->push_back("the driver rejected pipeline cache " + *path_ + "; it will be rebuilt");
    ci.initialDataSize = 0;
    ci.pInitialData = nullptr;
    VK_CHECK(vkCreatePipelineCache(ctx.device(), &ci, nullptr, &cache));
    payload.clear();
  }
  cache_ = vk::UniquePipelineCache(cache, {ctx.device()});
  loaded_ = !payload.empty();
  loaded_bytes_ = payload.size();
}

void PipelineCache::save(std::vector<std::string>* warnings) const {
  if (!path_) return;
  size_t size = 0;
  VK_CHECK(vkGetPipelineCacheData(ctx_.device(), cache_, &size, nullptr));
  if (loaded_ && size == loaded_bytes_) return;  // nothing new to keep
  std::vector<unsigned char> file(kHeaderBytes + size);
  if (size) VK_CHECK(vkGetPipelineCacheData(ctx_.device(), cache_, &size, file.data() + kHeaderBytes));
  file.resize(kHeaderBytes + size);
  const uint64_t payload_size = size;
  const uint32_t sum = crc(file.data() + kHeaderBytes, size);
  std::memcpy(file.data(), kMagic, 8);
  std::memcpy(file.data() + 8, &payload_size, 8);
  std::memcpy(file.data() + 16, &sum, 4);
  try {
    std::filesystem::create_directories(std::filesystem::path(*path_).parent_path());
    write_bytes_atomically(*path_, file, Place::Owned);  // a link at its name is replaced, not written through
  } catch (const std::exception& e) {
    if (warnings) warnings->push_back(std::string("pipeline cache not saved: ") + e.what());
  }
}

}  // namespace vkphong
