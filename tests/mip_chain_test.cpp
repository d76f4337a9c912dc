// The CPU mip chain (renderer/frame/mip_chain.h) against closed forms: sizes,
// linear-space averaging of sRGB texels, exact box weights for odd sizes.
// Expected codes are computed in double and rounded once; the chain filters
// in float, so a value within 1e-4 code of a rounding midpoint could differ
// by one code: none of the cases here is near one (checked by hand).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "frame/mip_chain.h"

namespace vkphong {
namespace {

double decode(int c) {
  const double s = c / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}
int encode(double v) {
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return int(std::lround(s * 255.0));
}

std::vector<uint8_t> image(int w, int h, uint8_t (*texel)(int x, int y, int c)) {
  std::vector<uint8_t> out;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) out.push_back(texel(x, y, c));
  return out;
}

TEST(MipChainTest, LevelSizesHalveDownToOneByOne) {
  EXPECT_EQ(full_mip_levels(1, 1), 1u);
  EXPECT_EQ(full_mip_levels(5, 3), 3u);
  EXPECT_EQ(full_mip_levels(256, 256), 9u);
  EXPECT_EQ(full_mip_levels(1, 7), 3u);
  auto chain = mip_chain(1, 7, std::vector<uint8_t>(7 * 4, 9), true);
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].width, 1);
  EXPECT_EQ(chain[0].height, 3);
  EXPECT_EQ(chain[1].width, 1);
  EXPECT_EQ(chain[1].height, 1);
}

// sRGB black and white average to linear 0.5, code 188 -- not the sRGB-space
// mean 128; alpha is linear: (10 + 21) / 2 = 15.5 -> 16. UNORM data: 128.
TEST(MipChainTest, SrgbTexelsAverageInLinearSpaceDataAndAlphaAsTheyAre) {
  const std::vector<uint8_t> texels = {0, 0, 0, 10, 255, 255, 255, 21};
  const auto srgb = mip_chain(2, 1, texels, true);
  ASSERT_EQ(srgb.size(), 1u);
  EXPECT_EQ(encode(0.5), 188);
  EXPECT_EQ(srgb[0].rgba, (std::vector<uint8_t>{188, 188, 188, 16}));
  EXPECT_EQ(mip_chain(2, 1, texels, false)[0].rgba, (std::vector<uint8_t>{128, 128, 128, 16}));
}

// A uniform image stays itself at every level, for every code (the encoder
// inverts the decoder exactly).
TEST(MipChainTest, EveryCodeSurvivesTheRoundTrip) {
  for (int c = 0; c < 256; ++c) {
    const auto chain = mip_chain(3, 3, std::vector<uint8_t>(3 * 3 * 4, uint8_t(c)), true);
    ASSERT_EQ(chain.size(), 1u);
    EXPECT_EQ(chain[0].rgba, std::vector<uint8_t>(4, uint8_t(c))) << c;
  }
}

// 5x3 -> 2x1: output 0 covers source columns [0, 2.5) (weights 1, 1, 1/2 of
// 2.5), output 1 [2.5, 5); all three rows equally. -> 1x1: the mean of all 15.
TEST(MipChainTest, OddSizesWeighEveryTexelByItsCoverage) {
  auto texel = [](int x, int y, int c) -> uint8_t { return c == 3 ? 255 : uint8_t(x == 2 ? 255 : 20 + 40 * x + 30 * y); };
  const auto chain = mip_chain(5, 3, image(5, 3, texel), true);
  ASSERT_EQ(chain.size(), 2u);
  double left = 0.0, all = 0.0;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const double w = x < 2 ? 1.0 : x == 2 ? 0.5 : 0.0;
      left += w * decode(texel(x, y, 0)) / 7.5;
      all += decode(texel(x, y, 0)) / 15.0;
    }
  EXPECT_EQ(chain[0].rgba[0], encode(left));
  EXPECT_EQ(chain[1].rgba[0], encode(all));
  EXPECT_EQ(chain[1].rgba[3], 255);
}

}  // namespace
}  // namespace vkphong
