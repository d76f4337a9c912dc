// What each frame clears and renders (issue 15): the render area bounds what
// is drawn and changes no pixel, and the frame's GPU time includes its clear,
// also when nothing is drawn.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "bench/procedural.h"
#include "device_fixture.h"
#include "frame/prepared_frame.h"

namespace vkphong {
namespace {

class FrameClearTest : public test::DeviceTest {
 protected:
  // The image with the render area bounded and with the whole image, byte for byte.
  void expect_identical(const Scene& scene, RenderSettings s, bool expect_smaller) {
    s.bounded_render_area = false;
    auto whole = renderer_->prepare(scene, s);
    s.bounded_render_area = true;
    auto bounded = renderer_->prepare(scene, s);
    const VkRect2D area = bounded->render_area();
    if (expect_smaller) {
      EXPECT_LT(uint64_t(area.extent.width) * area.extent.height, uint64_t(s.width) * s.height / 2)
          << "the sphere covers a third of the image: its bounds should be well inside";
    }
    // Drawn twice: the second frame must not depend on what the first left behind.
    for (int frame = 0; frame < 2; ++frame) {
      whole->draw();
      bounded->draw();
      const Image a = whole->read_image(), b = bounded->read_image();
      ASSERT_EQ(a.pixels.size(), b.pixels.size());
      EXPECT_EQ(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)))
          << "frame " << frame << ": the bounded render area changed the image";
      // Every covered pixel lies inside the area.
      const size_t nc = a.channels.size();
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
          if (a.pixels[(size_t(y) * a.width + x) * nc + 3] != 0.0f) {
            ASSERT_GE(x, area.offset.x);
            ASSERT_LT(x, area.offset.x + int(area.extent.width));
            ASSERT_GE(y, area.offset.y);
            ASSERT_LT(y, area.offset.y + int(area.extent.height));
          }
    }
  }
  static Scene sphere() {
    bench::ProceduralSpec spec;
    spec.triangles = 2000;
    spec.lights = 2;
    Scene scene = bench::make_procedural_scene(spec);
    return scene;
  }
};

RenderSettings sized(int w, int h) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  return s;
}

TEST_F(FrameClearTest, BoundedRenderAreaChangesNoPixel) {
  const Scene scene = sphere();
  // The sphere framed by the default camera but in a wide image: its bounds are a part of it.
  for (ShadingModel model : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::FastPhong}) {
    RenderSettings s = sized(160, 48);
    s.shading = model;
    SCOPED_TRACE(to_string(model));
    expect_identical(scene, s, true);
  }
}

TEST_F(FrameClearTest, BoundedRenderAreaChangesNoPixelWithMsaaAovAndRgba16f) {
  const Scene scene = sphere();
  RenderSettings s = sized(160, 48);
  s.aov = true;
  expect_identical(scene, s, true);
  s.aov = false;
  s.samples = 4;
  expect_identical(scene, s, true);
  s.samples = 1;
  s.color_format = ColorFormat::Rgba16f;  // copied through a buffer, not read in place
  expect_identical(scene, s, true);
}

// A frame without an A plane clears only its R plane (coverage in the sign
// bit) and depth: the G, B pair holds whatever was there before, and the
// readback takes them only where R says a fragment was drawn, which rewrote
// them. Filled with NaN between two frames (in place, through the mapped
// linear images), they must change no byte of the image; a readback or a
// clear that trusted them would show the NaNs.
TEST_F(FrameClearTest, UnclearedPlanesAreNeverReadWhereNothingWasDrawn) {
  const Scene scene = sphere();
  for (const bool bounded : {true, false}) {
    SCOPED_TRACE(bounded ? "bounded render area" : "whole image");
    RenderSettings s = sized(160, 48);
    s.shading = ShadingModel::Gouraud;
    s.bounded_render_area = bounded;
    auto frame = renderer_->prepare(scene, s);
    ASSERT_TRUE(frame->attachment_layout().coverage_in_sign) << "an opaque single-sample frame has no A plane";
    ASSERT_EQ(2u, frame->color_attachments().size()) << "the R plane and the G, B pair";
    EXPECT_EQ(2, frame->attachment_layout()[1].components);
    frame->draw();
    const Image first = frame->read_image();
    for (size_t a = 1; a < frame->color_attachments().size(); ++a) {
      const vk::Image& plane = frame->color_attachments()[a];
      if (!plane.mapped()) GTEST_SKIP() << "the attachments are not read in place on this device";
      auto* bytes = static_cast<char*>(const_cast<void*>(plane.mapped()));
      for (int y = 0; y < s.height; ++y) {
        auto* row = reinterpret_cast<uint32_t*>(bytes + y * plane.row_pitch());
        std::fill(row, row + s.width * frame->attachment_layout()[a].components, 0x7fc00000u);  // a quiet NaN
      }
    }
    frame->draw();
    const Image second = frame->read_image();
    ASSERT_EQ(first.pixels.size(), second.pixels.size());
    EXPECT_EQ(0, std::memcmp(first.pixels.data(), second.pixels.data(), first.pixels.size() * sizeof(float)));
    EXPECT_TRUE(std::all_of(second.pixels.begin(), second.pixels.end(), [](float v) { return std::isfinite(v); }));
  }
}

TEST_F(FrameClearTest, NothingVisibleIsAOnePixelArea) {
  Scene scene = sphere();
  Camera camera = scene.cameras.empty() ? Camera{} : scene.cameras[0];
  // Everything behind the camera would make the bounds the whole image (w <= 0):
  // instead move the mesh far to the side, in front of the eye.
  for (Primitive& p : scene.primitives)
    for (glm::vec3& v : p.positions) v.x += 1e4f;
  auto frame = renderer_->prepare(scene, sized(64, 48));
  EXPECT_EQ(frame->render_area().extent.width, 1u);
  EXPECT_EQ(frame->render_area().extent.height, 1u);
  frame->draw();
  const Image image = frame->read_image();
  EXPECT_TRUE(std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return v == 0.0f; }));
  (void)camera;
}

// The frame's clear is inside its timestamps. Before issue 15, a frame that
// drew nothing read ~0.1 ms of GPU time against ~14 ms submit->fence at
// 1920x1080 (lavapipe ran the render pass's clear after the last timestamp).
// Not a speed test: it checks that the GPU span accounts for most of what the
// frame costs, with a wide margin (half of the fastest submit->fence, less
// 0.3 ms of submit overhead), using the median of 7 frames.
TEST_F(FrameClearTest, EmptyFrameGpuTimeIncludesItsClear) {
  Scene scene;
  scene.materials.push_back(default_material());
  scene.bounds_min = glm::dvec3(-1.0);
  scene.bounds_max = glm::dvec3(1.0);
  RenderSettings s = sized(1920, 1080);
  s.bounded_render_area = false;  // a whole-image clear every frame, the costly case
  auto frame = renderer_->prepare(scene, s);
  frame->draw();  // warm-up
  std::vector<double> gpu, cpu;
  for (int i = 0; i < 7; ++i) {
    const FrameStats st = frame->draw();
    gpu.push_back(st.gpu_ms);
    cpu.push_back(st.cpu_ms);
  }
  std::sort(gpu.begin(), gpu.end());
  const double fastest_cpu = *std::min_element(cpu.begin(), cpu.end());
  std::printf("empty 1920x1080 frame: GPU median %.3f ms, fastest submit->fence %.3f ms\n", gpu[3], fastest_cpu);
  EXPECT_GE(gpu[3], 0.5 * fastest_cpu - 0.3) << "the GPU time misses most of the frame (its clear?)";
}

}  // namespace
}  // namespace vkphong
