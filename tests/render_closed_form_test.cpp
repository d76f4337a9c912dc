// The renderer against the CPU reference on a scene whose geometry is known in
// closed form: a square facing the camera, lit by a point light. The pixel's
// surface point is found by intersecting the ray through the pixel centre
// with the plane, computed here independently of the renderer's camera code.
//
// Tolerance: 1e-4 relative (+1e-6 absolute for near-black values). The GPU
// evaluates in fp32 (about 6e-8 relative per operation); the specular power
// n = 20 multiplies the cosine's relative error by n, and positions are
// interpolated, so errors reach ~1e-6. 1e-4 leaves margin without hiding a
// wrong convention, which shifts values by percents.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "plane_scene.h"
#include "reference/lighting.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

constexpr int kW = 96, kH = 72;
constexpr double kYfov = 0.9, kCamZ = 2.5;
constexpr int kGrid = 3;  // 3 x 3 quads, 18 triangles

const glm::dvec3 kEye(0.0, 0.0, kCamZ);
const glm::dvec3 kLightPos(0.4, 0.6, 1.2);
const glm::dvec3 kLightIntensity(2.0, 1.8, 1.6);
const glm::dvec3 kSceneAmbient(0.2, 0.2, 0.2);

// Vertex normals tilted away from the centre, so Phong's interpolation and
// renormalisation matter.
glm::vec3 tilted_normal(const glm::vec3& p) { return glm::normalize(glm::vec3(0.35f * p.x, 0.35f * p.y, 1.0f)); }

Material expected_material() {
  Material m;
  m.ambient = {0.1, 0.2, 0.3};
  m.diffuse = {0.5, 0.4, 0.3};
  m.specular = {0.6, 0.6, 0.6};
  m.shininess = 20.0;
  m.specular_model = SpecularModel::Phong;
  return m;
}

std::vector<Light> expected_lights() {
  Light l;
  l.type = LightType::Point;
  l.position = kLightPos;
  l.intensity = kLightIntensity;  // colour x intensity; 1/d^2 fall-off, no range
  return {l};
}

struct PlaneScene {
  TestMesh mesh;
  std::string path;
};

PlaneScene write_closed_form_plane(const std::string& dir, const std::string& technique) {
  PlaneScene s;
  s.mesh = grid_plane(1.0f, kGrid);
  for (size_t i = 0; i < s.mesh.positions.size(); ++i) s.mesh.normals[i] = tilted_normal(s.mesh.positions[i]);
  GltfWriter w;
  Material m = expected_material();
  int mat = w.add_common_material(technique, glm::vec3(m.ambient), glm::vec3(m.diffuse), glm::vec3(m.specular),
                                  m.shininess);
  int mesh = w.add_mesh(s.mesh, mat);
  w.add_node({{"mesh", mesh}});
  int light = w.add_light({{"type", "point"}, {"color", {1.0, 0.9, 0.8}}, {"intensity", 2.0}});
  w.add_node({{"translation", {kLightPos.x, kLightPos.y, kLightPos.z}},
              {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  w.json()["cameras"] = {{{"type", "perspective"},
                          {"perspective", {{"yfov", kYfov}, {"znear", 0.1}, {"aspectRatio", double(kW) / kH}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, kCamZ}}});
  w.set_scene_extras({{"ambient", {kSceneAmbient.x, kSceneAmbient.y, kSceneAmbient.z}}});
  s.path = w.write(dir + "/plane.gltf");
  return s;
}

// Where the ray through pixel (x, y)'s centre meets the plane z = 0.
glm::dvec3 pixel_hit(int x, int y) {
  const double t = std::tan(kYfov / 2.0), aspect = double(kW) / kH;
  const double ndc_x = 2.0 * (x + 0.5) / kW - 1.0, ndc_y = 2.0 * (y + 0.5) / kH - 1.0;
  glm::dvec3 dir(ndc_x * aspect * t, -ndc_y * t, -1.0);  // row 0 at the top: +Y
  return kEye + dir * kCamZ;
}

glm::dvec3 shade_at(const glm::dvec3& p, const glm::dvec3& n) {
  reference::SurfacePoint sp;
  sp.position = p;
  sp.normal = glm::normalize(n);
  return reference::shade(expected_material(), expected_lights(), kSceneAmbient, sp, kEye).total();
}

glm::dvec3 pixel(const Image& img, int x, int y) {
  return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)};
}

// True when p lies at least `margin` (in plane units) inside the square, so
// coverage of the pixel is not in doubt.
bool well_inside(const glm::dvec3& p, double margin) { return std::abs(p.x) < 1 - margin && std::abs(p.y) < 1 - margin; }

class ClosedFormTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("closed_form");
  }
  RenderResult render_plane(ShadingModel model, const PlaneScene& plane) {
    Scene scene = load_gltf(plane.path);
    RenderSettings s;
    s.width = kW;
    s.height = kH;
    s.shading = model;
    return render(scene, s);
  }
  void expect_close(const glm::dvec3& got, const glm::dvec3& want, int x, int y, double& worst) {
    for (int c = 0; c < 3; ++c) {
      double err = std::abs(got[c] - want[c]);
      worst = std::max(worst, err / std::max(want[c], 1e-6));
      ASSERT_LE(err, 1e-4 * want[c] + 1e-6) << "pixel (" << x << "," << y << ") channel " << c << ": got " << got[c]
                                            << ", reference " << want[c];
    }
  }
  // Compares every `step`-th pixel whose hit lies well inside the square with
  // `want(hit, triangle)` (nullopt: skip that pixel); returns how many it compared.
  template <class Want>
  int compare_inside(const RenderResult& r, const PlaneScene& plane, int step, double& worst, Want want) {
    int checked = 0;
    for (int y = 0; y < kH; y += step)
      for (int x = 0; x < kW; x += step) {
        const glm::dvec3 p = pixel_hit(x, y);
        if (!well_inside(p, 0.03)) continue;
        const std::optional<glm::dvec3> w = want(p, locate(plane.mesh, p));
        if (!w) continue;
        expect_close(pixel(r.image, x, y), *w, x, y, worst);
        ++checked;
      }
    return checked;
  }
  std::string dir_;
};

// The interpolated file normal at the hit (the Phong model's, before renormalising).
glm::dvec3 interpolated_normal(const PlaneScene& plane, const TriangleHit& h) {
  glm::dvec3 n(0.0);
  for (int k = 0; k < 3; ++k) n += h.bary[k] * glm::dvec3(plane.mesh.normals[h.tri[k]]);
  return n;
}

TEST_F(ClosedFormTest, PhongEqualsReferenceAtEachPixelCentreHit) {
  PlaneScene plane = write_closed_form_plane(dir_, "PHONG");
  RenderResult r = render_plane(ShadingModel::Phong, plane);
  double worst = 0.0;
  int checked = compare_inside(r, plane, 1, worst, [&](const glm::dvec3& p, const TriangleHit& h) {
    return std::optional<glm::dvec3>(shade_at(p, interpolated_normal(plane, h)));
  });
  EXPECT_GT(checked, kW * kH / 4);
  RecordProperty("max_relative_error", std::to_string(worst));
  std::printf("phong: %d pixels, max relative error %.3g\n", checked, worst);
}

TEST_F(ClosedFormTest, GouraudEqualsBarycentricInterpolationOfVertexReference) {
  PlaneScene plane = write_closed_form_plane(dir_, "PHONG");
  RenderResult r = render_plane(ShadingModel::Gouraud, plane);
  double worst = 0.0;
  int checked = compare_inside(r, plane, 1, worst, [&](const glm::dvec3&, const TriangleHit& h) {
    glm::dvec3 want(0.0);
    for (int k = 0; k < 3; ++k)
      want += h.bary[k] * shade_at(glm::dvec3(plane.mesh.positions[h.tri[k]]), glm::dvec3(plane.mesh.normals[h.tri[k]]));
    return std::optional<glm::dvec3>(want);
  });
  EXPECT_GT(checked, kW * kH / 4);
  std::printf("gouraud: %d pixels, max relative error %.3g\n", checked, worst);
}

TEST_F(ClosedFormTest, FlatGivesEachTriangleTheReferenceAtItsCentroid) {
  PlaneScene plane = write_closed_form_plane(dir_, "PHONG");
  RenderResult r = render_plane(ShadingModel::Flat, plane);
  double worst = 0.0;
  int checked = compare_inside(r, plane, 1, worst, [&](const glm::dvec3&, const TriangleHit& h) {
    if (std::min({h.bary.x, h.bary.y, h.bary.z}) < 0.02) return std::optional<glm::dvec3>();  // on an edge: either triangle may own it
    glm::dvec3 centroid(0.0);
    for (int k = 0; k < 3; ++k) centroid += glm::dvec3(plane.mesh.positions[h.tri[k]]) / 3.0;
    // The geometric normal of every triangle of the plane is +Z, whatever the vertex normals say.
    return std::optional<glm::dvec3>(shade_at(centroid, {0, 0, 1}));
  });
  EXPECT_GT(checked, kW * kH / 5);
  std::printf("flat: %d pixels, max relative error %.3g\n", checked, worst);
}

TEST_F(ClosedFormTest, BlinnOverrideMatchesReferenceBlinn) {
  PlaneScene plane = write_closed_form_plane(dir_, "PHONG");
  Scene scene = load_gltf(plane.path);
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.shading = ShadingModel::Phong;
  s.specular = SpecularModel::Blinn;
  RenderResult r = render(scene, s);
  double worst = 0.0;
  int checked = compare_inside(r, plane, 3, worst, [&](const glm::dvec3& p, const TriangleHit& h) {
    reference::SurfacePoint sp;
    sp.position = p;
    sp.normal = glm::normalize(interpolated_normal(plane, h));
    return std::optional<glm::dvec3>(
        reference::shade(expected_material(), expected_lights(), kSceneAmbient, sp, kEye, SpecularModel::Blinn).total());
  });
  EXPECT_GT(checked, kW * kH / 40);
}

TEST_F(ClosedFormTest, RowZeroIsTheTopAndAlphaIsCoverage) {
  // A square in the upper-left quadrant of the view only.
  TestMesh m;
  m.positions = {{-1.0f, 0.2f, 0.0f}, {-0.2f, 0.2f, 0.0f}, {-0.2f, 1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f}};
  m.normals.assign(4, {0, 0, 1});
  m.indices = {0, 1, 2, 0, 2, 3};
  GltfWriter w;
  int mat = w.add_common_material("LAMBERT", {0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 1);
  w.add_node({{"mesh", w.add_mesh(m, mat)}});
  int light = w.add_light({{"type", "directional"}});  // travels along -Z: lights the +Z face head-on
  w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  w.json()["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", kYfov}, {"znear", 0.1}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, kCamZ}}});
  Scene scene = load_gltf(w.write(dir_ + "/corner.gltf"));
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  RenderResult r = render(scene, s);
  int covered = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      glm::dvec3 p = pixel_hit(x, y);
      const float a = r.image.at(x, y, 3);
      const bool inside = p.x > -1 && p.x < -0.2 && p.y > 0.2 && p.y < 1;
      const bool near_edge = std::abs(p.x + 1) < 0.03 || std::abs(p.x + 0.2) < 0.03 || std::abs(p.y - 0.2) < 0.03 ||
                             std::abs(p.y - 1) < 0.03;
      if (near_edge) continue;
      if (inside) {
        ++covered;
        ASSERT_EQ(a, 1.0f) << x << "," << y;
        ASSERT_NEAR(r.image.at(x, y, 0), 1.0, 1e-5) << "directional light head-on, kd = 1";
        ASSERT_LT(x, kW / 2);
        ASSERT_LT(y, kH / 2) << "the upper-left square must land in the top rows";
      } else {
        ASSERT_EQ(a, 0.0f) << x << "," << y;
        ASSERT_EQ(r.image.at(x, y, 0), 0.0f);
      }
    }
  EXPECT_GT(covered, 100);
}

}  // namespace
}  // namespace vkphong::test
