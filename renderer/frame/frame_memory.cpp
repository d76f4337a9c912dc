#include "frame/frame_memory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

#include <vulkan/vulkan.h>

#include "frame/render_target.h"
#include "shading/attachments.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong {
namespace {

constexpr uint64_t kDepthBytesPerSample = 4;  // kDepthFormat, D32_SFLOAT

constexpr uint64_t kHostBytesPerComponent = 4;  // the image read back: a float per pixel and component

struct Limits {
  uint64_t max_allocation = UINT64_MAX;  // the device's maxMemoryAllocationSize
  uint64_t memory = UINT64_MAX;          // the machine's physical memory
};

Limits limits_of(const vk::Context& ctx) {
  Limits limits;
  VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &m3;
  vkGetPhysicalDeviceProperties2(ctx.physical_device(), &props);
  if (m3.maxMemoryAllocationSize > 0) limits.max_allocation = m3.maxMemoryAllocationSize;
  // Not the device's heap size: lavapipe reports a 2 GiB heap and allocates past it from host RAM.
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) limits.memory = uint64_t(pages) * uint64_t(page);
  return limits;
}

bool fits(const FrameMemory& m, const Limits& limits) {
  return m.largest_allocation <= limits.max_allocation && m.total <= limits.memory;
}

}  // namespace

FrameMemory frame_memory(int width, int height, ColorFormat format, int samples, bool aov, bool readback_buffers) {
  const uint64_t pixels = uint64_t(std::max(width, 0)) * uint64_t(std::max(height, 0));
  const uint64_t s = uint64_t(std::max(samples, 1));
  const uint64_t depth = pixels * kDepthBytesPerSample * s;
  FrameMemory m;
  m.largest_allocation = depth;
  m.total = depth;
  for (const AttachmentChannels& a : frame_attachments(aov, BeautyLayout::Planes)) {  // with an A plane: the most
    const uint64_t color = pixels * uint64_t(a.components) * color_bytes_per_component(format);
    const uint64_t msaa_color = s > 1 ? color * s : 0;
    m.largest_allocation = std::max({m.largest_allocation, color, msaa_color});
    m.total += color + msaa_color + (readback_buffers ? color : 0) + pixels * uint64_t(a.components) * kHostBytesPerComponent;
  }
  return m;
}

void check_frame_memory(const vk::Context& ctx, int width, int height, ColorFormat format, int samples, bool aov,
                        bool readback_buffers) {
  const Limits limits = limits_of(ctx);
  const FrameMemory need = frame_memory(width, height, format, samples, aov, readback_buffers);
  if (fits(need, limits)) return;
  double lo = 0.0, hi = 1.0;  // the largest scale of (width, height) that fits, by bisection
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    const FrameMemory m = frame_memory(std::max(1, int(width * mid)), std::max(1, int(height * mid)), format, samples,
                                       aov, readback_buffers);
    (fits(m, limits) ? lo : hi) = mid;
  }
  const std::string what = std::string(to_string(format)) +
                           (samples > 1 ? ", " + std::to_string(samples) + " samples" : "") +
                           (aov ? ", " + std::to_string(frame_attachments(true, BeautyLayout::Planes).size()) + " AOV layers" : "");
  const std::string why =
      need.largest_allocation > limits.max_allocation
          ? "its largest image needs " + describe_bytes(need.largest_allocation) + ", more than the " +
                describe_bytes(limits.max_allocation) + " " + ctx.device_name() + " allocates at once"
          : "it needs " + describe_bytes(need.total) + " of memory, more than this machine's " +
                describe_bytes(limits.memory);
  fail(ErrorKind::Usage, "--size " + std::to_string(width) + "x" + std::to_string(height) + " (" + what + "): " + why +
                             "; the largest frame of this shape that fits is " + std::to_string(std::max(1, int(width * lo))) +
                             "x" + std::to_string(std::max(1, int(height * lo))) +
                             (format == ColorFormat::Rgba32f ? " (--color-format rgba16f halves the colour images)" : ""));
}

std::string describe_bytes(uint64_t bytes) {
  char text[32];
  const double mib = double(bytes) / (1024.0 * 1024.0);
  if (mib >= 1024.0)
    std::snprintf(text, sizeof text, "%.1f GiB", mib / 1024.0);
  else
    std::snprintf(text, sizeof text, "%.0f MiB", std::ceil(mib));
  return text;
}

}  // namespace vkphong
