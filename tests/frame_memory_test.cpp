// frame_memory(): the bytes a frame's attachments need, in closed form.
#include "frame/frame_memory.h"

#include <gtest/gtest.h>

namespace vkphong {
namespace {

constexpr uint64_t kGiB = uint64_t(1) << 30;

TEST(FrameMemory, SingleSampleRgba32fIsSixteenBytesPerPixelPlusDepthAndTheHostCopy) {
  const FrameMemory m = frame_memory(16384, 16384, ColorFormat::Rgba32f, 1, false, false);
  EXPECT_EQ(m.largest_allocation, kGiB);           // 2^28 pixels x 4 bytes: a plane of the beauty, or depth
  EXPECT_EQ(m.total, 4 * kGiB + 4 * kGiB + kGiB);  // colour (4 planes), the host's copy, depth (4 bytes)
  const FrameMemory aov = frame_memory(16384, 16384, ColorFormat::Rgba32f, 1, true, false);
  EXPECT_EQ(aov.largest_allocation, 4 * kGiB);     // an RGBA32F layer
  EXPECT_EQ(aov.total, 7 * (4 * kGiB + 4 * kGiB) + kGiB);
}

TEST(FrameMemory, ReadbackBuffersAovLayersAndSamplesEachAddTheirShare) {
  const uint64_t pixels = 1000 * 500;
  const FrameMemory m = frame_memory(1000, 500, ColorFormat::Rgba16f, 4, true, true);
  // per layer: the resolved image (8 B), the 4-sample image (32 B), its readback (8 B), the host copy (16 B)
  EXPECT_EQ(m.total, 7 * pixels * (8 + 32 + 8 + 16) + pixels * 4 * 4);
  EXPECT_EQ(m.largest_allocation, pixels * 32);
  const FrameMemory beauty = frame_memory(1000, 500, ColorFormat::Rgba16f, 4, false, true);
  // per plane: 2 + 8 + 2 B and the host's 4 B; the largest is a 4-sample plane or the 4-sample depth (16 B)
  EXPECT_EQ(beauty.total, 4 * pixels * (2 + 8 + 2 + 4) + pixels * 4 * 4);
  EXPECT_EQ(beauty.largest_allocation, pixels * 16);
}

TEST(FrameMemory, DescribesBytesInMibAndGib) {
  EXPECT_EQ(describe_bytes(4 * kGiB), "4.0 GiB");
  EXPECT_EQ(describe_bytes(512u << 20), "512 MiB");
  EXPECT_EQ(describe_bytes((512u << 20) + 1), "513 MiB");  // rounded up: never less than needed
}

}  // namespace
}  // namespace vkphong
