// Device tests share one pattern: a Vulkan context with validation on (when
// VKPHONG_VALIDATION=1, as ctest sets it), and a check after every test, once
// the context is destroyed, that the validation layer said nothing.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "frame/frame_renderer.h"
#include "vk/context.h"

namespace vkphong::test {

class DeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_ = std::make_unique<vk::Context>();
    // A test that silently ran without the layer could not catch a message.
    if (vk::ContextOptions::validation_requested_by_environment()) {
      ASSERT_TRUE(ctx_->validation_enabled());
    }
    renderer_ = std::make_unique<FrameRenderer>(*ctx_);
  }
  // After the Context is destroyed: the layer reports objects still alive
  // (leaks) at vkDestroyDevice.
  void TearDown() override {
    auto log = ctx_->validation_log();
    renderer_.reset();
    ctx_.reset();
    auto messages = log->messages();
    EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
  }
  RenderResult render(const Scene& scene, const RenderSettings& s) { return renderer_->render(scene, s); }

  std::unique_ptr<vk::Context> ctx_;
  std::unique_ptr<FrameRenderer> renderer_;
};

}  // namespace vkphong::test
