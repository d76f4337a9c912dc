// The face-normal fallback on the GPU: a fragment whose interpolated normal is
// exactly zero is lit with the triangle's geometric normal (from the
// position's derivatives, shaders/face_normal.glsl), in the lean Phong pair and
// in the full one (--aov), and the pipelines compile the fallback wherever an
// interpolated normal can vanish (can_interpolate_to_zero, scene/normals.h).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

constexpr int kSize = 64;

// The triangle (-1,-1), (1,-1), (-1,1) in z = 0, filling the lower-left half of
// an orthographic 64 x 64 view of [-1, 1]^2, lit head-on by a white directional
// light. Its vertex normals are +Z, -Z, -Z: the interpolated normal is
// (0, 0, -(x + y) - 1), exactly 0 on the line x + y = -1, which passes through
// the pixel centres (i, j = i + 32) (x = (i + 0.5)/32 - 1, y = 1 - (j + 0.5)/32;
// every value a binary fraction, so the interpolation hits 0 exactly).
std::string cancelling_normals_scene(const std::string& dir) {
  GltfWriter w;
  TestMesh mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, -1}, {0, 0, -1}};
  mesh.indices = {0, 1, 2};
  w.add_mesh(mesh, w.add_common_material("LAMBERT", {0, 0, 0}, {0.5f, 0.5f, 0.5f}, {0, 0, 0}, 1.0));
  w.add_node({{"mesh", 0}});
  w.add_light({{"type", "directional"}, {"intensity", 1.0}});
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  w.json()["cameras"] = {{{"type", "orthographic"},
                          {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.5}, {"zfar", 10.0}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
  w.set_scene_extras({{"ambient", {0.0, 0.0, 0.0}}});
  return w.write(dir + "/cancelling.gltf");
}

class NormalFallbackRenderTest : public DeviceTest {};

TEST_F(NormalFallbackRenderTest, AVanishingNormalIsLitWithTheFaceNormal) {
  const Scene scene = load_gltf(cancelling_normals_scene(make_temp_dir("fallback")));
  RenderSettings settings;
  settings.width = settings.height = kSize;
  ASSERT_TRUE(analyse(scene, settings).normal_fallback);
  settings.shading = ShadingModel::Phong;
  for (bool aov : {false, true}) {  // phong_lean.frag, phong.frag's AOV build
    const char* model = aov ? "phong --aov" : "phong";
    settings.aov = aov;
    const RenderResult r = render(scene, settings);
    const Image& img = r.image;
    ASSERT_EQ(img.channels[0], "R");
    // Off the line: lit (0.5) where the normal is +Z (x + y < -1, j > i + 32), unlit where -Z.
    EXPECT_NEAR(img.at(2, 60, 0), 0.5f, 1e-6f) << model;
    EXPECT_EQ(img.at(10, 30, 0), 0.0f) << model;
    EXPECT_EQ(img.at(10, 30, 3), 1.0f) << model << ": inside the triangle";
    // On it: the face normal, +Z (the counter-clockwise side, towards the camera).
    int on_line = 0;
    for (int i = 0; i < 32; ++i) {
      const int j = i + 32;
      on_line += std::abs(img.at(i, j, 0) - 0.5f) <= 1e-6f;
    }
    EXPECT_EQ(on_line, 32) << model << ": pixels on the zero line lit with the face normal";
  }
}

}  // namespace
}  // namespace vkphong::test
