// The camera on the GPU, against closed forms:
// - an image of another aspect than the camera's is never stretched: a
//   sphere's silhouette is round at every --size, perspective and orthographic;
// - an orthographic camera's eye is at infinity: a flat quad under a
//   directional light is uniform (V is the same everywhere) in every shading
//   model, and equals the CPU reference's value with the homogeneous eye;
// - the framing camera fills the documented fraction of a wide, flat box's image.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "bench/procedural.h"
#include "device_fixture.h"
#include "gltf_writer.h"
#include "reference/lighting.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

struct Extent {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// The covered pixels' bounding box (A above one half).
Extent coverage(const Image& img) {
  Extent e;
  const int a = img.channel_index("A");
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y, a) > 0.5f) {
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x);
        e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
      }
  return e;
}

class CameraRenderTest : public DeviceTest {};

// A unit sphere 6 in front of a camera made for a square image (aspectRatio 1,
// or xmag = ymag), drawn at 64x32, 32x64 and 48x48. The silhouette is a circle
// of diameter D pixels (perspective: tan(asin(1/6)) / tan(yfov/2) = 0.40 of the
// height; orthographic: 1 / ymag = 0.40 of the height), so
// its bounding box is D x D up to the pixel grid: each edge of the box moves by
// less than one pixel with where the circle falls on the pixel centres, so
// |width - height| <= 2 and each within 2 of D. A stretched image (the camera's
// aspect kept) would make the 64x32 box twice as wide as high.
TEST_F(CameraRenderTest, SphereIsRoundAtEveryImageAspect) {
  Scene scene = bench::make_procedural_scene({bench::Shape::Sphere, 4000, 1, 0});
  Camera& c = scene.cameras.at(0);
  c.camera_to_world = glm::dmat4(1.0);
  c.camera_to_world[3] = glm::dvec4(0, 0, 6.0, 1.0);
  c.yfov = 0.8;
  c.aspect_ratio = 1.0;
  c.znear = 0.1;
  c.zfar = 0.0;
  for (bool ortho : {false, true}) {
    c.projection = ortho ? Camera::Projection::Orthographic : Camera::Projection::Perspective;
    c.xmag = c.ymag = 2.5;
    c.zfar = ortho ? 20.0 : 0.0;
    const std::array<std::pair<int, int>, 3> sizes = {{{64, 32}, {32, 64}, {48, 48}}};
    for (auto [w, h] : sizes) {
      RenderSettings settings;
      settings.width = w, settings.height = h;
      settings.shading = ShadingModel::Gouraud;
      const Extent e = coverage(render(scene, settings).image);
      // The vertical field of view spans the image's height, whatever its width.
      const double diameter = ortho ? h / c.ymag : h * (1.0 / std::sqrt(35.0)) / std::tan(c.yfov / 2.0);
      SCOPED_TRACE(std::string(ortho ? "orthographic " : "perspective ") + std::to_string(w) + "x" + std::to_string(h));
      EXPECT_LE(std::abs(e.width() - e.height()), 2) << e.width() << " x " << e.height();
      EXPECT_NEAR(e.width(), diameter, 2.0);
      EXPECT_NEAR(e.height(), diameter, 2.0);
      EXPECT_NEAR(0.5 * (e.x0 + e.x1 + 1), 0.5 * w, 1.0) << "centred";
    }
  }
}

// The quad [-1, 1]^2 in z = 0, facing +Z, filling a 32x32 orthographic view
// from z = 5; a PHONG material with a strong, narrow highlight (ks 0.6, n 16);
// one directional light from (1, 1, 2)/sqrt 6. With V = +Z at every pixel, N,
// L and V are the same everywhere: every covered pixel has one value, the
// reference's. (With the eye at the camera's position, V would tilt by up to
// atan(sqrt 2 / 5) = 16 degrees across the quad: the test checks that this
// would move the specular term by far more than the tolerance.)
std::string ortho_quad_scene(const std::string& dir) {
  GltfWriter w;
  w.add_mesh(grid_plane(1.0f, 4), w.add_common_material("PHONG", {0, 0, 0}, {0.3f, 0.3f, 0.3f}, {0.6f, 0.6f, 0.6f}, 16.0));
  w.add_node({{"mesh", 0}});
  w.add_light({{"type", "directional"}, {"intensity", 1.0}});
  // The light travels along its local -Z: rotate local +Z onto (1, 1, 2)/sqrt 6.
  const glm::dvec3 to_light = glm::normalize(glm::dvec3(1, 1, 2));
  const glm::dvec3 axis = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), to_light));
  const double half = 0.5 * std::acos(to_light.z);
  w.add_node({{"rotation", {axis.x * std::sin(half), axis.y * std::sin(half), axis.z * std::sin(half), std::cos(half)}},
              {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  w.json()["cameras"] = {{{"type", "orthographic"},
                          {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.5}, {"zfar", 10.0}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
  w.set_scene_extras({{"ambient", {0.0, 0.0, 0.0}}});
  return w.write(dir + "/ortho_quad.gltf");
}

TEST_F(CameraRenderTest, OrthographicViewOfAFlatQuadIsUniform) {
  const Scene scene = load_gltf(ortho_quad_scene(make_temp_dir("ortho")));
  const Camera& camera = scene.cameras.at(0);
  reference::SurfacePoint centre;
  centre.position = {0.0, 0.0, 0.0};
  centre.normal = {0.0, 0.0, 1.0};
  const double want = reference::shade(scene.materials.at(0), scene.lights, scene.ambient, centre,
                                       homogeneous_eye(camera)).total().x;
  // The convention this replaces: a point eye at the camera's position, seen from a corner.
  reference::SurfacePoint corner = centre;
  corner.position = {-1.0, -1.0, 0.0};
  const double point_eye = reference::shade(scene.materials.at(0), scene.lights, scene.ambient, corner, camera.eye()).total().x;
  // fp32 arithmetic on values below 1: a few ulp of 1 (1.2e-7 each) per step of
  // normalize, pow and the sums; 1e-5 leaves a wide margin and is still 1000x
  // below the point eye's change.
  const double tolerance = 1e-5;
  ASSERT_GT(std::abs(point_eye - want), 1000.0 * tolerance) << "the scene must be sensitive to V";
  for (ShadingModel model : kAllShadingModels) {
    RenderSettings settings;
    settings.width = settings.height = 32;
    settings.shading = model;
    const Image img = render(scene, settings).image;
    double lo = INFINITY, hi = -INFINITY;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        ASSERT_EQ(img.at(x, y, 3), 1.0f) << "the quad fills the view";
        lo = std::min(lo, double(img.at(x, y, 0)));
        hi = std::max(hi, double(img.at(x, y, 0)));
      }
    SCOPED_TRACE(to_string(model));
    EXPECT_LE(hi - lo, tolerance) << "not uniform: " << lo << " .. " << hi;
    EXPECT_NEAR(lo, want, tolerance);
    EXPECT_NEAR(hi, want, tolerance);
  }
}

// A wide flat box (8 x 0.5 x 2) framed at 64x48: its projection is centred
// and spans 1 - kFramingMargin = 95% of the image's width (60.8 of 64 pixels:
// 60 or 61 covered columns, 61 or 62 with the pixel grid's rounding at both
// ends), and fits within 95% of its height.
TEST_F(CameraRenderTest, FramingCameraFillsTheMarginOnAWideFlatBox) {
  Scene scene = bench::make_procedural_scene({bench::Shape::Sphere, 200, 1, 0});
  Primitive box;
  box.name = "box";
  for (int k = 0; k < 8; ++k) {
    box.positions.push_back(glm::vec3(k & 1 ? 4.0f : -4.0f, k & 2 ? 0.25f : -0.25f, k & 4 ? 1.0f : -1.0f));
    box.normals.push_back(glm::normalize(box.positions.back()));
  }
  // Each face as two triangles, in both windings: whichever side faces the camera is drawn.
  const std::array<std::array<uint32_t, 4>, 6> faces = {{{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}}};
  for (auto [a, b, c, d] : faces)
    for (uint32_t i : {a, b, c, a, c, d, a, c, b, a, d, c}) box.indices.push_back(i);
  scene.primitives = {box};
  scene.cameras.clear();  // the framing camera
  RenderSettings settings;
  settings.width = 64, settings.height = 48;
  settings.shading = ShadingModel::Gouraud;
  const Extent e = coverage(render(scene, settings).image);
  const double span = (1.0 - kFramingMargin) * settings.width;
  EXPECT_NEAR(e.width(), span, 1.5) << "columns " << e.x0 << " .. " << e.x1;
  EXPECT_NEAR(0.5 * (e.x0 + e.x1 + 1), 32.0, 1.0) << "centred";
  EXPECT_LE(e.height(), (1.0 - kFramingMargin) * settings.height + 1.0);
  EXPECT_GE(e.y0, 1);
  EXPECT_LE(e.y1, settings.height - 2);
}

}  // namespace
}  // namespace vkphong::test
