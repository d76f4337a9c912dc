// What a frame's attachments cost in device memory, checked before anything is
// allocated: a size the device cannot hold is refused up front with the memory
// it would need and the largest size that fits, instead of failing half-way
// (lavapipe allocates at most 2 GiB at once: a 16384x16384 RGBA32F AOV layer
// is 4 GiB, a 4-sample plane of the beauty too).
#pragma once

#include <cstdint>
#include <string>

#include "shading/render_settings.h"

namespace vkphong {
namespace vk { class Context; }

struct FrameMemory {
  uint64_t largest_allocation = 0;  // bytes: the biggest single image or buffer on the device
  uint64_t total = 0;               // bytes: the device's attachments and readback buffers, and the
                                    // host's copy of the image (lavapipe's device memory is host RAM)
};

// What the frame PreparedFrame creates needs: its colour images (the planar
// beauty, or the AOV layers: shading/attachments.h), their multisampled twins
// when samples > 1, the depth image, readback buffers unless the images are
// read in place, and the image read back.
FrameMemory frame_memory(int width, int height, ColorFormat format, int samples, bool aov, bool readback_buffers);

// Fails (ErrorKind::Usage, one line with the memory needed and the largest frame
// of the same shape that fits) when the frame's largest image is more than the
// device allocates at once (maxMemoryAllocationSize), or the whole is more than
// the machine's physical memory (where the kernel would kill the process instead).
void check_frame_memory(const vk::Context& ctx, int width, int height, ColorFormat format, int samples, bool aov,
                        bool readback_buffers);

// "4.0 GiB", "512 MiB": for messages.
std::string describe_bytes(uint64_t bytes);

}  // namespace vkphong
