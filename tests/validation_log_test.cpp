// The validation layer reports the objects still alive when a device is
// destroyed, so the device tests (device_fixture.h) and the command line check
// its messages after the Context is gone. A sampler leaked on purpose must be
// reported then, and not before: a check before destruction would miss it.
#include <memory>

#include <gtest/gtest.h>

#include "util/error.h"
#include "vk/context.h"

namespace vkphong::test {
namespace {

TEST(ValidationLog, AnObjectLeakedOnPurposeIsReportedOnceTheContextIsDestroyed) {
  if (!vk::ContextOptions::validation_requested_by_environment())
    GTEST_SKIP() << "VKPHONG_VALIDATION=1 is not set (ctest sets it): no layer to report the leak";
  auto ctx = std::make_unique<vk::Context>();
  ASSERT_TRUE(ctx->validation_enabled());
  auto log = ctx->validation_log();
  VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  VkSampler leaked = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateSampler(ctx->device(), &sci, nullptr, &leaked), VK_SUCCESS);
  EXPECT_TRUE(log->messages().empty()) << log->messages().front();
  EXPECT_NO_THROW(log->require_none());

  ctx.reset();
  const auto messages = log->messages();
  ASSERT_FALSE(messages.empty()) << "the leaked VkSampler was not reported at vkDestroyDevice";
  bool names_the_sampler = false;
  for (const auto& m : messages) names_the_sampler |= m.find("VkSampler") != std::string::npos;
  EXPECT_TRUE(names_the_sampler) << messages.front();
  EXPECT_THROW(log->require_none(), Error);
}

}  // namespace
}  // namespace vkphong::test
