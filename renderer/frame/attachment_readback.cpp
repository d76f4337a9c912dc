#include "frame/attachment_readback.h"

#include <cmath>
#include <cstdint>
#include <string>

#include <Imath/half.h>

#include "frame/render_target.h"
#include "util/error.h"
#include "vk/barrier.h"

namespace vkphong {

using vk::image_barrier;

void record_copy_to_buffer(VkCommandBuffer cmd, VkImage image, VkBuffer buffer, int width, int height) {
  image_barrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {uint32_t(width), uint32_t(height), 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                     VK_ACCESS_2_HOST_READ_BIT);
}

namespace {

// One component of an attachment's row, as float (RGBA16F: a half widened exactly).
float component(const char* row, int index, ColorFormat format) {
  if (format == ColorFormat::Rgba32f) return reinterpret_cast<const float*>(row)[index];
  Imath::half h;
  h.setBits(reinterpret_cast<const uint16_t*>(row)[index]);
  return float(h);
}

// How an output channel comes from its component: as stored, or (the R plane
// carrying coverage) its magnitude, or 1 where its sign bit is clear; the
// planes beside it (never cleared) as stored where that bit is clear, else 0.
enum class ChannelRead { Value, Magnitude, Coverage, Drawn };
struct ChannelSource {
  const char* base;       // the attachment's first row
  VkDeviceSize pitch;     // bytes per row
  int components, component;
  ChannelRead read;
};

// One row of one output channel from its attachment's `row`, into out[x * stride].
void decode_channel_row(const ChannelSource& s, const char* row, const char* coverage_row, int width,
                        ColorFormat format, float* out, size_t stride) {
  if (s.read == ChannelRead::Drawn) {
    for (int x = 0; x < width; ++x)
      out[size_t(x) * stride] =
          std::signbit(component(coverage_row, x, format)) ? 0.0f : component(row, x * s.components + s.component, format);
    return;
  }
  if (format == ColorFormat::Rgba32f && s.components == 1 && s.read == ChannelRead::Value) {  // a plane of floats
    const float* in = reinterpret_cast<const float*>(row);
    for (int x = 0; x < width; ++x) out[size_t(x) * stride] = in[x];
    return;
  }
  for (int x = 0; x < width; ++x) {
    const float v = component(row, x * s.components + s.component, format);
    out[size_t(x) * stride] = s.read == ChannelRead::Value       ? v
                              : s.read == ChannelRead::Magnitude ? std::fabs(v)
                                                                 : (std::signbit(v) ? 0.0f : 1.0f);
  }
}

}  // namespace

// The attachments as one interleaved image: R, G, B, A, then each AOV layer's
// named channels (attachments.h). Row 0 is the top row in every source.
Image read_attachments(const std::vector<vk::Image>& colors, const std::vector<vk::Buffer>& readbacks,
                       AttachmentLayout layout, int width, int height, ColorFormat format) {
  Image image;
  image.width = width;
  image.height = height;
  std::vector<ChannelSource> sources;  // per output channel
  for (size_t a = 0; a < layout.size(); ++a) {
    const VkDeviceSize row_bytes = VkDeviceSize(width) * layout[a].components * color_bytes_per_component(format);
    const char* base = static_cast<const char*>(readbacks.empty() ? colors[a].mapped() : readbacks[a].mapped());
    const VkDeviceSize pitch = readbacks.empty() ? colors[a].row_pitch() : row_bytes;
    const ChannelRead read = !layout.coverage_in_sign ? ChannelRead::Value : a == 0 ? ChannelRead::Magnitude : ChannelRead::Drawn;
    for (int c = 0; c < layout[a].components; ++c)
      if (const char* name = layout[a].channels[size_t(c)]) {
        image.channels.push_back(name);
        sources.push_back({base, pitch, layout[a].components, c, read});
      }
  }
  if (layout.coverage_in_sign) {  // A after B, from the R plane
    image.channels.push_back("A");
    sources.push_back(sources.front());
    sources.back().read = ChannelRead::Coverage;
  }
  const size_t nc = image.channels.size();
  image.pixels.resize(size_t(width) * height * nc);
  for (int y = 0; y < height; ++y) {
    float* out = image.pixels.data() + size_t(y) * width * nc;
    const char* coverage_row = sources.front().base + y * sources.front().pitch;  // the R plane's, with ChannelRead::Drawn
    for (size_t k = 0; k < nc; ++k)
      decode_channel_row(sources[k], sources[k].base + y * sources[k].pitch, coverage_row, width, format, out + k, nc);
  }
  return image;
}

// RGBA16F holds at most 65504. Brighter radiance comes back as 65504 (lavapipe
// saturates the conversion; measured) or as Inf/NaN elsewhere: either way the
// value is lost, so such an image is refused, never returned as a result.
void check_half_range(const Image& image) {
  size_t bad = 0;
  for (float v : image.pixels) bad += !(std::abs(v) < kHalfFloatMax);  // also counts NaN
  if (bad)
    fail(ErrorKind::Input, "--color-format rgba16f: " + std::to_string(bad) +
                               " value(s) reached the half-float limit 65504 (or were not finite); "
                               "render with --color-format rgba32f");
}

}  // namespace vkphong
