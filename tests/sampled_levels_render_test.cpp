// Dropping the mip levels a frame cannot sample (frame/sampled_levels.h)
// leaves the image unchanged: a minified noise texture (every level differs
// from its neighbours, so a level of detail off by one shows) rendered with
// only the levels the frame samples and with the full chain, under the
// scene's orthographic camera and a tilted perspective framing camera, with
// each mipmapped filter. *_MIPMAP_NEAREST: bit for bit the same image.
// *_MIPMAP_LINEAR: within 6e-8 (measured 3.0e-8, one float ulp at the
// texel values' 0.25-0.5): lavapipe blends two levels by the fraction of its
// level of detail, log2(rho) - j with the kept base 2^j smaller, which rounds
// in the last bit where log2(rho) does not; 8-bit codes cannot change by it.
// And the bound did drop levels there (not a comparison of two full chains).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "device_fixture.h"
#include "frame/sampled_levels.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"
#include "textured_quads.h"

namespace vkphong::test {
namespace {

class SampledLevelsRenderTest : public DeviceTest {};

TestTexture noise_texture(int size) {
  TestTexture t{size, size, std::vector<unsigned char>(size_t(size) * size * 4, 255)};
  std::mt19937 rng(7);
  for (size_t i = 0; i < t.rgba.size(); ++i)
    if (i % 4 != 3) t.rgba[i] = static_cast<unsigned char>(rng() & 0xff);
  return t;
}

TEST_F(SampledLevelsRenderTest, OnlyTheSampledLevelsGiveTheFullChainsImage) {
  constexpr int kSize = 24, kTexels = 256;  // ~10 texels a pixel: levels 0 and 1 are finer than any pixel samples
  const std::string dir = make_temp_dir("sampled_levels");
  const TexturedQuad quad{0.0, {0, 0}, {1, 1}, lambert_textured(), 0.9};
  for (int min_filter : {9984, 9985, 9986, 9987}) {  // every *_MIPMAP_* filter
    const nlohmann::json sampler = {{"magFilter", 9729}, {"minFilter", min_filter}};
    const Scene scene = load_gltf(write_textured_quads(dir + "/scene.gltf", {quad}, sampler, noise_texture(kTexels)));
    for (int camera : {0, RenderSettings::kFramingCamera}) {
      const Camera view = camera == 0 ? scene.cameras.at(0) : framing_camera(scene, 1.0);
      const glm::dmat4 view_proj = projection_matrix(view, 1.0) * view_matrix(view);
      const uint32_t finest = finest_sampled_levels(scene, ShadingModel::Phong, view_proj, kSize, kSize).at(0);
      EXPECT_GE(finest, 1u) << "camera " << camera;
      RenderSettings s;
      s.width = s.height = kSize;
      s.shading = ShadingModel::Phong;
      s.camera = camera;
      s.drop_unsampled_mip_levels = true;  // off by default (RenderSettings says why)
      const Image dropped = render(scene, s).image;
      s.drop_unsampled_mip_levels = false;
      const Image full = render(scene, s).image;
      ASSERT_EQ(dropped.pixels.size(), full.pixels.size());
      size_t differing = 0, covered = 0;
      float most = 0.0f;
      for (size_t i = 0; i < full.pixels.size(); ++i) {
        most = std::max(most, std::abs(dropped.pixels[i] - full.pixels[i]));
        differing += std::memcmp(&dropped.pixels[i], &full.pixels[i], sizeof(float)) != 0;
        covered += i % 4 == 3 && full.pixels[i] == 1.0f;
      }
      const bool nearest_level = min_filter == 9984 || min_filter == 9985;
      if (nearest_level) {
        EXPECT_EQ(differing, 0u) << "minFilter " << min_filter << ", camera " << camera;
      }
      EXPECT_LE(most, 6e-8f) << "minFilter " << min_filter << ", camera " << camera << ", finest level " << finest;
      EXPECT_GT(covered, size_t(kSize * kSize / 3));  // the quad is in view
    }
  }
}

}  // namespace
}  // namespace vkphong::test
