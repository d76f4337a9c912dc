// frame_memory(): the bytes a frame's attachments need, in closed form.
#include "frame/frame_memory.h"

#include <gtest/gtest.h>

namespace vkphong {
namespace {

constexpr uint64_t kGiB = uint64_t(1) << 30;

TEST(FrameMemory, SingleSampleRgba32fIsSixteenBytesPerPixelPlusDepthAndTheHostCopy) {
  const FrameMemory m = frame_memory(16384, 16384, ColorFormat::Rgba32f, 1, 1, false);
  EXPECT_EQ(m.largest_allocation, 4 * kGiB);      // 2^28 pixels x 16 bytes
  EXPECT_EQ(m.total, 4 * kGiB + 4 * kGiB + kGiB);  // colour, the host's copy, depth (4 bytes)
}

TEST(FrameMemory, ReadbackBuffersAovLayersAndSamplesEachAddTheirShare) {
  const uint64_t pixels = 1000 * 500;
  const FrameMemory m = frame_memory(1000, 500, ColorFormat::Rgba16f, 4, 7, true);
  // per layer: the resolved image (8 B), the 4-sample image (32 B), its readback (8 B), the host copy (16 B)
  EXPECT_EQ(m.total, 7 * pixels * (8 + 32 + 8 + 16) + pixels * 4 * 4);
  EXPECT_EQ(m.largest_allocation, pixels * 32);
}

TEST(FrameMemory, DescribesBytesInMibAndGib) {
  EXPECT_EQ(describe_bytes(4 * kGiB), "4.0 GiB");
  EXPECT_EQ(describe_bytes(512u << 20), "512 MiB");
  EXPECT_EQ(describe_bytes((512u << 20) + 1), "513 MiB");  // rounded up: never less than needed
}

}  // namespace
}  // namespace vkphong
