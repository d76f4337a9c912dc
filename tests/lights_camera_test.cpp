// What vkphong adds to a real file that lacks it, against closed forms, with
// no Vulkan device: the framing camera (the bounding sphere inside the frame
// for any aspect, seen from above), the default light rig (camera-fixed plain
// lights the CPU reference evaluates, chosen by --lights), and the
// KHR_texture_transform matrix (the extension's worked example and an
// anisotropic scale with offset and rotation).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "frame/frame_renderer.h"
#include "gltf_writer.h"
#include "reference/lighting.h"
#include "scene/camera.h"
#include "scene/default_lights.h"
#include "scene/gltf_loader.h"

namespace vkphong {
namespace {

using nlohmann::json;

constexpr double kPi = 3.141592653589793;

// Clip-space position of a world point through the camera, as the renderer projects it.
glm::dvec4 clip(const Camera& c, double aspect, const glm::dvec3& p) {
  return projection_matrix(c, aspect) * view_matrix(c) * glm::dvec4(p, 1.0);
}

// The framing camera's closed form (camera.h): the points' projection is
// centred and spans exactly (1 - margin) of the image on one axis, and at most
// that on the other, for tall, square and wide images; a box's 8 corners
// (framing_camera(lo, hi)) and a cloud of points alike.
void expect_framed(const Camera& c, const std::vector<glm::dvec3>& points, double aspect) {
  EXPECT_EQ(c.aspect_ratio, 0.0) << "the aspect must follow the viewport (--size)";
  EXPECT_TRUE(c.synthesized);
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::dvec3& p : points) {
    const glm::dvec4 q = clip(c, aspect, p);
    ASSERT_GT(q.w, c.znear) << "a point is behind the near plane";
    lo = glm::min(lo, glm::dvec2(q) / q.w);
    hi = glm::max(hi, glm::dvec2(q) / q.w);
  }
  const double limit = 1.0 - kFramingMargin;
  EXPECT_LE(std::max(-lo.x, hi.x), limit + 1e-9);
  EXPECT_LE(std::max(-lo.y, hi.y), limit + 1e-9);
  EXPECT_NEAR(lo.x + hi.x, 0.0, 1e-9) << "centred horizontally";
  EXPECT_NEAR(lo.y + hi.y, 0.0, 1e-9) << "centred vertically";
  EXPECT_NEAR(std::max(hi.x, hi.y), limit, 1e-9) << "one axis is filled to the margin";
}

TEST(FramingCamera, ProjectionIsCentredAndFillsTheMarginForEveryAspect) {
  const glm::dvec3 lo(-3.0, 0.5, 2.0), hi(1.0, 4.0, 2.5);  // any box, not centred on the origin
  std::vector<glm::dvec3> corners, cloud;
  for (int k = 0; k < 8; ++k) corners.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  for (int i = 0; i < 200; ++i)  // a deterministic scatter, the shape of no box
    cloud.push_back({std::sin(1.3 * i) * 2.0 + 5.0, std::cos(0.7 * i) * std::sin(0.3 * i), std::sin(2.1 * i + 1.0) * 0.5});
  for (double aspect : {0.25, 0.5, 1.0, 4.0 / 3.0, 16.0 / 9.0, 3.0}) {
    SCOPED_TRACE("aspect " + std::to_string(aspect));
    expect_framed(framing_camera(lo, hi, aspect), corners, aspect);
    expect_framed(framing_camera(cloud, aspect), cloud, aspect);
  }
}

// A wide flat box: the width is the axis that fills, to the margin, and the
// box's edges land where the closed form says: x = +-(1 - margin) in NDC.
TEST(FramingCamera, WideFlatBoxSpansTheMarginOfTheWidth) {
  const glm::dvec3 lo(-4.0, -0.25, -1.0), hi(4.0, 0.25, 1.0);
  const double aspect = 4.0 / 3.0;
  const Camera c = framing_camera(lo, hi, aspect);
  double max_x = 0.0, max_y = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec4 q = clip(c, aspect, {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    max_x = std::max(max_x, std::abs(q.x / q.w));
    max_y = std::max(max_y, std::abs(q.y / q.w));
  }
  EXPECT_NEAR(max_x, 1.0 - kFramingMargin, 1e-12);
  EXPECT_LT(max_y, 0.5) << "flat: far from the margin vertically";
}

// Square pixels at any image aspect: a point at camera-space (u, u, -d)
// lands as far right of the centre as above it, in pixels (x_ndc width =
// y_ndc height), whatever the camera's own aspect (aspectRatio, xmag / ymag);
// the vertical extent is the camera's (yfov, ymag) at every aspect.
TEST(CameraProjection, KeepsTheVerticalFieldOfViewAndNeverStretches) {
  for (bool ortho : {false, true}) {
    Camera c;
    c.projection = ortho ? Camera::Projection::Orthographic : Camera::Projection::Perspective;
    c.yfov = 0.9;
    c.aspect_ratio = 1.5;
    c.xmag = 3.0, c.ymag = 2.0;
    c.zfar = ortho ? 100.0 : 0.0;
    c.camera_to_world = glm::dmat4(1.0);
    for (double aspect : {0.5, 1.0, 1.5, 3.0}) {
      const glm::dvec4 q = clip(c, aspect, {0.3, 0.3, -4.0});
      const double x = q.x / q.w, y = -q.y / q.w;  // y up
      EXPECT_NEAR(x * aspect, y, 1e-12) << (ortho ? "orthographic" : "perspective") << ", aspect " << aspect;
      EXPECT_NEAR(y, ortho ? 0.3 / c.ymag : 0.3 / 4.0 / std::tan(c.yfov / 2.0), 1e-12);
    }
  }
}

// The orthographic eye is at infinity: V is the direction towards the camera
// at every point (the reference with the homogeneous eye); a perspective eye is
// its position.
TEST(CameraProjection, OrthographicEyeIsADirection) {
  Camera c;
  c.projection = Camera::Projection::Orthographic;
  const double a = 0.4;
  c.camera_to_world = glm::dmat4(glm::dvec4(std::cos(a), 0, -std::sin(a), 0), glm::dvec4(0, 1, 0, 0),
                                 glm::dvec4(std::sin(a), 0, std::cos(a), 0), glm::dvec4(3, 2, 7, 1));
  const glm::dvec4 e = homogeneous_eye(c);
  EXPECT_EQ(e.w, 0.0);
  EXPECT_NEAR(glm::length(glm::dvec3(e) - glm::dvec3(std::sin(a), 0, std::cos(a))), 0.0, 1e-15);
  c.projection = Camera::Projection::Perspective;
  EXPECT_EQ(homogeneous_eye(c), glm::dvec4(3, 2, 7, 1));
  // Blinn with n = 1, light along N: spec = N.H, H = normalize(N + V); the same at two points for w = 0.
  Material m;
  m.diffuse = glm::dvec3(0.0);
  m.specular = glm::dvec3(1.0);
  m.shininess = 1.0;
  m.specular_model = SpecularModel::Blinn;
  Light light;
  light.type = LightType::Directional;
  light.direction = {0, 0, -1};
  light.intensity = glm::dvec3(1.0);
  reference::SurfacePoint p0, p1;
  p0.normal = p1.normal = {0, 0, 1};
  p1.position = {5, -3, 0};
  const glm::dvec3 V = glm::dvec3(e);
  const double want = glm::dot(glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(0, 0, 1) + V));
  for (const auto& p : {p0, p1})
    EXPECT_NEAR(reference::shade(m, {light}, glm::dvec3(0.0), p, e).specular.x, want, 1e-15);
}

// A ground plane (zero height) is seen from above at the documented
// elevation, its top face towards the camera, and covers a real band of the
// image rather than an edge-on line.
TEST(FramingCamera, FlatPlaneIsSeenFromAbove) {
  const glm::dvec3 lo(-5.0, 0.0, -5.0), hi(5.0, 0.0, 5.0);
  const Camera c = framing_camera(lo, hi, 4.0 / 3.0);
  const glm::dvec3 eye = c.eye();
  const glm::dvec3 forward = glm::normalize(glm::dvec3(c.camera_to_world * glm::dvec4(0, 0, -1, 0)));
  const glm::dvec3 up = glm::normalize(glm::dvec3(c.camera_to_world * glm::dvec4(0, 1, 0, 0)));
  EXPECT_NEAR(std::asin(-forward.y), kFramingElevation, 1e-12);  // looks down by the elevation
  EXPECT_NEAR(clip(c, 4.0 / 3.0, {0, 0, 0}).x, 0.0, 1e-12) << "the centre is on the image's vertical midline";
  EXPECT_GT(up.y, 0.0) << "image up stays world up";
  EXPECT_NEAR(glm::dot(glm::dvec3(c.camera_to_world * glm::dvec4(1, 0, 0, 0)), glm::dvec3(1, 0, 0)), 1.0, 1e-12)
      << "the image's right is world +X, as for a camera on +Z";
  // The plane's near and far edge centres (z = +5, z = -5) project sin(20 deg)-ish
  // of the depth apart: a band of the frame, top face visible.
  const double aspect = 4.0 / 3.0;
  const glm::dvec4 near_edge = clip(c, aspect, {0, 0, 5}), far_edge = clip(c, aspect, {0, 0, -5});
  const double band = std::abs(near_edge.y / near_edge.w - far_edge.y / far_edge.w) / 2.0;  // in frame heights
  EXPECT_GT(band, 0.15);
  for (const glm::dvec3& p : {lo, hi, glm::dvec3(lo.x, 0, hi.z), glm::dvec3(hi.x, 0, lo.z)})
    EXPECT_GT(glm::dot(glm::dvec3(0, 1, 0), eye - p), 0.0) << "the top face (+Y) faces the eye";
}

TEST(FramingCamera, DegenerateBoundsStillGiveAFiniteCamera) {
  const Camera c = framing_camera(glm::dvec3(2.0), glm::dvec3(2.0), 1.0);  // a single point
  EXPECT_TRUE(std::isfinite(c.eye().x) && std::isfinite(c.eye().y) && std::isfinite(c.eye().z));
  EXPECT_GT(c.znear, 0.0);
}

// ---------------------------------------------------------------- default lights

Scene scene_with(bool light, glm::dvec3 ambient) {
  Scene s;
  if (light) s.lights.push_back(Light{});
  s.ambient = ambient;
  s.bounds_min = glm::dvec3(-1.0);
  s.bounds_max = glm::dvec3(1.0);
  return s;
}

TEST(DefaultLights, ChosenByModeAndByWhatTheSceneHas) {
  EXPECT_TRUE(uses_default_lights(scene_with(false, glm::dvec3(0.0)), LightsMode::Auto));
  EXPECT_FALSE(uses_default_lights(scene_with(true, glm::dvec3(0.0)), LightsMode::Auto));
  EXPECT_FALSE(uses_default_lights(scene_with(false, glm::dvec3(0.0, 0.0, 0.1)), LightsMode::Auto))
      << "extras.ambient alone is the scene's own lighting";
  EXPECT_FALSE(uses_default_lights(scene_with(false, glm::dvec3(0.0)), LightsMode::Scene));
  EXPECT_TRUE(uses_default_lights(scene_with(true, glm::dvec3(0.5)), LightsMode::Default));
  for (LightsMode m : {LightsMode::Auto, LightsMode::Scene, LightsMode::Default})
    EXPECT_EQ(parse_lights_mode(to_string(m)), m);
  EXPECT_FALSE(parse_lights_mode("none"));
}

// The rig is fixed in camera space: for a camera turned 90 degrees about Y
// (looking down world -X) the key, up-left of the view, comes from world
// (+X side, up, and the camera's left = world +Z).
TEST(DefaultLights, FollowTheCamera) {
  Camera c;
  c.camera_to_world = glm::dmat4(glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(1, 0, 0, 0),
                                 glm::dvec4(10, 2, 3, 1));  // right = -Z, up = +Y, back = +X
  const std::vector<Light> lights = default_lights(c);
  ASSERT_EQ(lights.size(), 2u);
  const double k = 1.0 / std::sqrt(3.0);
  // towards the key in camera space (-k, k, k): world = -k*right + k*up + k*back = (k, k, k)
  EXPECT_NEAR(lights[0].direction.x, -k, 1e-12);
  EXPECT_NEAR(lights[0].direction.y, -k, 1e-12);
  EXPECT_NEAR(lights[0].direction.z, -k, 1e-12);
  for (const Light& l : lights) {
    EXPECT_EQ(l.type, LightType::Directional);
    EXPECT_NEAR(glm::length(l.direction), 1.0, 1e-12);
  }
}

// Intensities, through the CPU reference: a white Lambert surface facing the
// key gets key 0.8 + ambient 0.2 (the fill is 101 degrees away), one facing
// the camera 0.8/sqrt(3) + 0.3 * 2/3 + 0.2, and no normal more than 1.
TEST(DefaultLights, WhiteDiffuseNeverExceedsOne) {
  Camera c;  // at the origin, looking down -Z
  Scene s = scene_with(false, glm::dvec3(0.0));
  apply_default_lights(s, c);
  EXPECT_TRUE(s.default_lights);
  EXPECT_EQ(s.ambient, glm::dvec3(kDefaultAmbient));
  Material white;
  white.ambient = white.diffuse = glm::dvec3(1.0);
  white.specular = glm::dvec3(0.0);
  auto lit = [&](const glm::dvec3& n) {
    reference::SurfacePoint sp;
    sp.position = glm::dvec3(0, 0, -5);
    sp.normal = glm::normalize(n);
    return reference::shade(white, s.lights, s.ambient, sp, c.eye()).total().x;
  };
  EXPECT_NEAR(lit(kDefaultKey.towards_light), 1.0, 1e-12);
  EXPECT_NEAR(lit({0, 0, 1}), 0.8 / std::sqrt(3.0) + 0.3 * 2.0 / 3.0 + 0.2, 1e-12);
  // Over every normal of the hemisphere facing the camera: within [ambient, 1].
  double hi = 0.0, lo = 1e9;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 80; ++j) {
      const double th = 0.5 * kPi * i / 39, ph = 2 * kPi * j / 80;
      const double v = lit({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)});
      hi = std::max(hi, v);
      lo = std::min(lo, v);
    }
  EXPECT_LE(hi, 1.0 + 1e-12);
  EXPECT_GE(lo, kDefaultAmbient - 1e-12);
}

// resolve_lighting places the rig for the camera the render will use: the
// scene's own (--camera N) or the framing one, and leaves lit scenes alone.
TEST(DefaultLights, ResolvedForTheRendersCamera) {
  Scene s = scene_with(false, glm::dvec3(0.0));
  Camera turned;
  turned.camera_to_world = glm::dmat4(glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(1, 0, 0, 0),
                                      glm::dvec4(5, 0, 0, 1));
  s.cameras = {Camera{}, turned};
  RenderSettings settings;
  settings.camera = 1;
  std::vector<std::string> notes;
  ASSERT_TRUE(resolve_lighting(s, settings, &notes));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("default"), std::string::npos) << notes[0];
  const std::vector<Light> want = default_lights(turned);
  ASSERT_EQ(s.lights.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(s.lights[i].direction, want[i].direction);

  Scene framed = scene_with(false, glm::dvec3(0.0));  // no camera: the framing one, at 1024x768
  ASSERT_TRUE(resolve_lighting(framed, RenderSettings{}, nullptr));
  const Camera f = framing_camera(framed.bounds_min, framed.bounds_max, 1024.0 / 768.0);
  EXPECT_EQ(framed.lights[0].direction, default_lights(f)[0].direction);

  Scene lit = scene_with(true, glm::dvec3(0.0));
  EXPECT_FALSE(resolve_lighting(lit, RenderSettings{}, nullptr));
  EXPECT_EQ(lit.lights.size(), 1u);
  EXPECT_FALSE(lit.default_lights);
  settings = RenderSettings{};
  settings.lights = LightsMode::Default;
  notes.clear();
  EXPECT_TRUE(resolve_lighting(lit, settings, &notes));
  EXPECT_EQ(lit.lights.size(), 2u);
  EXPECT_NE(notes.at(0).find("replaced"), std::string::npos) << notes[0];
}

// ---------------------------------------------------------------- KHR_texture_transform

// A 1x1 PNG (any colour: only the matrix is checked here).
const char* const kPng1x1 =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNk+M9QDwADhgGAWjR9awAAAABJRU5ErkJggg==";

glm::dmat3 loaded_uv_transform(const json& transform) {
  test::GltfWriter w;
  test::TestMesh tri;
  tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.indices = {0, 1, 2};
  const int m = w.add_material(
      {{"pbrMetallicRoughness",
        {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", transform}}}}}}}});
  w.add_node({{"mesh", w.add_mesh(tri, m)}});
  w.json()["images"] = {{{"uri", kPng1x1}}};
  w.json()["textures"] = {{{"source", 0}}};
  w.json()["extensionsUsed"] = {"KHR_texture_transform"};
  const Scene s = load_gltf(w.write(test::make_temp_dir("texture_transform") + "/t.gltf"));
  return s.materials.at(s.primitives.at(0).material).map(MapSlot::Base).uv_transform;
}

glm::dvec2 apply(const glm::dmat3& t, glm::dvec2 uv) { return glm::dvec2(t * glm::dvec3(uv, 1.0)); }

// The extension's worked example: offset [0, 1], rotation pi/2, scale 0.5
// uses the lower-left quadrant of the image (glTF uv: v grows downwards), i.e.
// u' in [0, 0.5], v' in [0.5, 1]; the corners land on that quadrant's corners.
TEST(TextureTransform, WorkedExampleUsesTheLowerLeftQuadrant) {
  const glm::dmat3 t = loaded_uv_transform({{"offset", {0.0, 1.0}}, {"rotation", kPi / 2}, {"scale", {0.5, 0.5}}});
  const struct { glm::dvec2 uv, want; } corners[] = {
      {{0, 0}, {0.0, 1.0}}, {{1, 0}, {0.0, 0.5}}, {{0, 1}, {0.5, 1.0}}, {{1, 1}, {0.5, 0.5}}};
  for (const auto& c : corners) {
    const glm::dvec2 got = apply(t, c.uv);
    EXPECT_NEAR(got.x, c.want.x, 1e-12) << c.uv.x << "," << c.uv.y;
    EXPECT_NEAR(got.y, c.want.y, 1e-12) << c.uv.x << "," << c.uv.y;
  }
}

// Anisotropic scale with offset and rotation: the spec's order (scale, then
// rotation, then offset) with the rotation u' = c u + s v, v' = -s u + c v.
TEST(TextureTransform, AnisotropicScaleThenRotationThenOffset) {
  const double r = 0.7, sx = 2.0, sy = 0.25, ox = 0.3, oy = -0.6;
  const glm::dmat3 t = loaded_uv_transform({{"offset", {ox, oy}}, {"rotation", r}, {"scale", {sx, sy}}});
  for (const glm::dvec2 uv : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1), glm::dvec2(0.3, 0.8)}) {
    const double u = sx * uv.x, v = sy * uv.y;
    const glm::dvec2 want(std::cos(r) * u + std::sin(r) * v + ox, -std::sin(r) * u + std::cos(r) * v + oy);
    const glm::dvec2 got = apply(t, uv);
    EXPECT_NEAR(got.x, want.x, 1e-12) << uv.x << "," << uv.y;
    EXPECT_NEAR(got.y, want.y, 1e-12) << uv.x << "," << uv.y;
  }
}

}  // namespace
}  // namespace vkphong
