// fast-phong (docs/shading-fast-phong.md) against its own definition, computed
// here in double: per triangle, the CPU model at the three vertices and the
// three screen-space edge midpoints (mapped back to the 3D edge
// perspective-correctly), interpolated by the quadratic Lagrange polynomial in
// the pixel centre's screen-space barycentrics. The square is tilted 55 degrees
// away from the camera, so the depth w varies across each triangle and the
// screen-space midpoints are not the 3D ones: a renderer that used 3D midpoints
// or perspective-correct barycentrics would be off by percents.
//
// Then the reason to have it: its error against Phong falls as O(h^3) with the
// triangle size h (Gouraud's as O(h^2)).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "plane_scene.h"
#include "reference/lighting.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

constexpr double kYfov = 0.9, kCamZ = 2.5;
constexpr double kTilt = 55.0 * M_PI / 180.0;  // about +X: the square's top comes towards the camera

// The square's node rotation and its matrix (world = R local).
glm::dmat3 tilt_matrix() {
  const double c = std::cos(kTilt), s = std::sin(kTilt);
  return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));  // columns
}

struct TiltedPlane {
  TestMesh mesh;  // local coordinates (z = 0)
  std::string path;
  int width, height;
};

// A grid x grid square, normals leaning away from its centre, a point light
// and a Phong material with a sharp highlight; `double_sided` for the back-face case.
TiltedPlane write_tilted_plane(const std::string& dir, int grid, int width, int height, bool reversed = false,
                               bool smooth = false, const nlohmann::json& material_extras = nullptr) {
  TiltedPlane t{grid_plane(1.0f, grid), "", width, height};
  for (size_t i = 0; i < t.mesh.positions.size(); ++i) {
    const glm::vec3 p = t.mesh.positions[i];
    t.mesh.normals[i] = glm::normalize(glm::vec3(0.45f * p.x, 0.45f * p.y, 1.0f));
  }
  if (reversed) {  // front face away from the camera: drawn as a back face
    for (size_t k = 0; k + 2 < t.mesh.indices.size(); k += 3) std::swap(t.mesh.indices[k + 1], t.mesh.indices[k + 2]);
    for (glm::vec3& n : t.mesh.normals) n = -n;
  }
  GltfWriter w;
  nlohmann::json material = common_material("PHONG", {0.1f, 0.2f, 0.3f}, {0.5f, 0.4f, 0.3f}, {0.6f, 0.6f, 0.6f}, 20.0,
                                              material_extras);
  if (reversed) material["doubleSided"] = true;
  const int mesh = w.add_mesh(t.mesh, w.add_material(material));
  w.add_node({{"mesh", mesh}, {"rotation", {std::sin(kTilt / 2), 0.0, 0.0, std::cos(kTilt / 2)}}});
  const int light = w.add_light({{"type", "point"}, {"color", {1.0, 0.9, 0.8}}, {"intensity", 2.0}});
  // By default the light's terminator (N.L = 0) crosses the square: a kink no
  // polynomial reproduces. `smooth`: the light on the square's axis, 2 units
  // out, so N.L > 0.3 everywhere and the lit field is smooth on each triangle.
  const glm::dvec3 at = smooth ? tilt_matrix() * glm::dvec3(0.2, 0.3, 2.0) : glm::dvec3(0.3, 0.5, 1.4);
  w.add_node({{"translation", {at.x, at.y, at.z}}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
  w.json()["cameras"] = {{{"type", "perspective"},
                          {"perspective", {{"yfov", kYfov}, {"znear", 0.1}, {"aspectRatio", double(width) / height}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, kCamZ}}});
  w.set_scene_extras({{"ambient", {0.2, 0.2, 0.2}}});
  t.path = w.write(dir + "/tilted.gltf");
  return t;
}

struct Expected {
  bool inside = false;
  glm::dvec3 value{0.0};
};

// fast-phong's value at pixel (x, y) from the definition, in double.
// `screen_midpoints` false: the 3D edge midpoints instead (a wrong variant, to
// show the comparison can tell).
Expected fast_phong_at(const Scene& scene, const TiltedPlane& t, int x, int y, bool screen_midpoints = true) {
  const glm::dmat3 R = tilt_matrix();
  const glm::dvec3 eye(0.0, 0.0, kCamZ);
  const double tn = std::tan(kYfov / 2.0), aspect = double(t.width) / t.height;
  const double ndc_x = 2.0 * (x + 0.5) / t.width - 1.0, ndc_y = 2.0 * (y + 0.5) / t.height - 1.0;
  const glm::dvec3 dir(ndc_x * aspect * tn, -ndc_y * tn, -1.0);  // row 0 at the top
  const glm::dvec3 n = R * glm::dvec3(0, 0, 1);
  const double s = -glm::dot(eye, n) / glm::dot(dir, n);
  const glm::dvec3 local = glm::transpose(R) * (eye + s * dir);
  Expected e;
  // Away from the square's border, so coverage is not in doubt.
  if (!(s > 0) || std::abs(local.x) > 0.97 || std::abs(local.y) > 0.97) return e;
  const TriangleHit h = locate(t.mesh, local);
  // On a shared edge either triangle may own the pixel; both give the same
  // value up to rounding, but its screen barycentrics are then ~0: fine.
  glm::dvec3 P[3], N[3];
  double w[3];
  for (int k = 0; k < 3; ++k) {
    P[k] = R * glm::dvec3(t.mesh.positions[h.tri[k]]);
    N[k] = R * glm::dvec3(t.mesh.normals[h.tri[k]]);
    w[k] = kCamZ - P[k].z;  // clip w: the distance along the view axis
  }
  // Screen-space barycentrics from the 3D ones: lambda_i ~ beta_i w_i.
  glm::dvec3 lambda = h.bary * glm::dvec3(w[0], w[1], w[2]);
  lambda /= lambda.x + lambda.y + lambda.z;
  const Material& m = scene.materials.at(scene.primitives.at(0).material);
  // A back face (drawn for double-sided materials only) is lit with the flipped
  // normal, for the whole triangle: the shader decides per triangle too.
  const bool back = glm::dot(glm::cross(P[1] - P[0], P[2] - P[0]), eye - P[0]) < 0.0;
  const int ends[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
  const double weight[6] = {lambda[0] * (2 * lambda[0] - 1), lambda[1] * (2 * lambda[1] - 1),
                            lambda[2] * (2 * lambda[2] - 1), 4 * lambda[0] * lambda[1],
                            4 * lambda[1] * lambda[2],       4 * lambda[2] * lambda[0]};
  glm::dvec3 textured(0.0), rest(0.0), emission(0.0);
  for (int k = 0; k < 6; ++k) {
    const int i = ends[k][0], j = ends[k][1];
    const double u = i == j ? 0.0 : screen_midpoints ? w[i] / (w[i] + w[j]) : 0.5;  // the screen midpoint on the 3D edge
    reference::SurfacePoint sp;
    sp.position = glm::mix(P[i], P[j], u);
    sp.normal = glm::normalize(glm::mix(N[i], N[j], u));
    if (back && m.double_sided) sp.normal = -sp.normal;
    const reference::LightingTerms terms = reference::shade(m, scene.lights, scene.ambient, sp, eye);
    textured += weight[k] * (terms.ambient + terms.diffuse);
    rest += weight[k] * (terms.specular + terms.transmitted);
    emission = terms.emission;
  }
  e.inside = true;
  e.value = emission + glm::max(textured, 0.0) + glm::max(rest, 0.0);  // the shader's clamp per part
  return e;
}

class FastPhongTest : public DeviceTest {
 protected:
  // `model` nullopt: each material's own (extras.shading).
  RenderResult render_model(const Scene& scene, const TiltedPlane& t, std::optional<ShadingModel> model,
                            Precision p = Precision::Fp32) {
    RenderSettings s;
    s.width = t.width;
    s.height = t.height;
    s.shading = model;
    s.precision = p;
    return render(scene, s);
  }
};

// Tolerance 2e-5 relative + 2e-6 absolute (measured: 1.3e-6 relative, fp32
// and fp64 alike, since positions and barycentrics are fp32 in both): fp32
// lighting with n = 20 amplifies the cosine's rounding 20x, and the six
// polynomial weights reach +-1. Phong on the same plane differs from the
// definition by 0.42 relative (printed below), a wrong midpoint by percents.
void compare_with_definition(const Scene& scene, const TiltedPlane& t, const Image& img, const char* what) {
  double worst = 0.0;
  int checked = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const Expected e = fast_phong_at(scene, t, x, y);
      if (!e.inside) continue;
      ASSERT_GT(img.at(x, y, 3), 0.0f) << what << " pixel (" << x << "," << y << ") not covered";
      for (int c = 0; c < 3; ++c) {
        const double got = img.at(x, y, c), want = e.value[c], err = std::abs(got - want);
        worst = std::max(worst, err / std::max(want, 1e-6));
        ASSERT_LE(err, 2e-5 * want + 2e-6) << what << " pixel (" << x << "," << y << ") channel " << c << ": got "
                                           << got << ", definition " << want;
      }
      ++checked;
    }
  EXPECT_GT(checked, t.width * t.height / 6) << what;
  std::printf("%s: %d pixels, max relative error against the definition %.3g\n", what, checked, worst);
}

TEST_F(FastPhongTest, EqualsItsDefinitionOnATiltedPlaneUnderPerspective) {
  const TiltedPlane t = write_tilted_plane(make_temp_dir("fast_phong"), 3, 96, 72);
  const Scene scene = load_gltf(t.path);
  compare_with_definition(scene, t, render_model(scene, t, ShadingModel::FastPhong).image, "fast-phong fp32");
  compare_with_definition(scene, t, render_model(scene, t, ShadingModel::FastPhong, Precision::Fp64).image,
                          "fast-phong fp64");
  // The same plane as Phong: fast-phong is not Phong between its samples (so
  // the comparison above is not one Phong would pass as well).
  // Neither is Phong, nor the variant with 3D midpoints, close to the definition.
  const Image phong = render_model(scene, t, ShadingModel::Phong).image;
  const Image fast = render_model(scene, t, ShadingModel::FastPhong).image;
  double far = 0.0, midpoints = 0.0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const Expected e = fast_phong_at(scene, t, x, y), e3 = fast_phong_at(scene, t, x, y, false);
      if (e.inside)
        for (int c = 0; c < 3; ++c) {
          far = std::max(far, std::abs(phong.at(x, y, c) - e.value[c]) / e.value[c]);
          midpoints = std::max(midpoints, std::abs(fast.at(x, y, c) - e3.value[c]) / e3.value[c]);
        }
    }
  std::printf("against the definition: phong %.3g, fast-phong with 3D midpoints %.3g (max relative)\n", far,
              midpoints);
  EXPECT_GT(far, 1e-2);
  EXPECT_GT(midpoints, 1e-3);
}

// Small triangles (quads ~10 pixels across, 2048 triangles): at a few edge
// pixels the rasteriser's barycentrics fall a hair outside the triangle.
TEST_F(FastPhongTest, EqualsItsDefinitionOnSmallTriangles) {
  const TiltedPlane t = write_tilted_plane(make_temp_dir("fast_phong_small"), 32, 320, 240);
  const Scene scene = load_gltf(t.path);
  compare_with_definition(scene, t, render_model(scene, t, ShadingModel::FastPhong).image, "fast-phong, grid 32");
}

TEST_F(FastPhongTest, MaterialExtrasSelectIt) {
  const TiltedPlane t = write_tilted_plane(make_temp_dir("fast_phong_extras"), 3, 96, 72, false, false,
                                           {{"shading", "fast-phong"}});
  const Scene scene = load_gltf(t.path);
  ASSERT_EQ(scene.materials.at(scene.primitives.at(0).material).shading, ShadingModel::FastPhong);
  compare_with_definition(scene, t, render_model(scene, t, std::nullopt).image, "fast-phong from extras.shading");
}

TEST_F(FastPhongTest, BackFacesOfDoubleSidedMaterialsUseTheFlippedNormal) {
  const TiltedPlane t = write_tilted_plane(make_temp_dir("fast_phong_back"), 3, 96, 72, true);
  const Scene scene = load_gltf(t.path);
  compare_with_definition(scene, t, render_model(scene, t, ShadingModel::FastPhong).image, "fast-phong back face");
}

// Error against Phong (fp32, same mesh) as the grid is refined: the maximum
// over the covered pixels, absolute, with the light placed so that the field
// is smooth on every triangle (a terminator's kink is O(h) for any
// interpolant). A quadratic interpolant's error is O(h^3): halving h divides
// it by ~8 once h is small against the highlight (n = 20); a linear one's
// (Gouraud) by ~4. Measured: 6.8 then 7.5 for fast-phong, 3.8 then 3.7 for
// Gouraud at grids 16, 32, 64 (768x576, quads ~50 to ~12 px across); the bound
// 5.5 sits between the orders. The finest grid leaves the error ~100x above
// fp32 rounding (~1e-6).
TEST_F(FastPhongTest, ErrorAgainstPhongFallsAsTheCubeOfTriangleSize) {
  const std::string dir = make_temp_dir("fast_phong_h");
  const int grids[] = {16, 32, 64};
  double fast[3], gouraud[3];
  for (int g = 0; g < 3; ++g) {
    const TiltedPlane t = write_tilted_plane(dir, grids[g], 768, 576, false, true);
    const Scene scene = load_gltf(t.path);
    const Image phong = render_model(scene, t, ShadingModel::Phong).image;
    const Image fp = render_model(scene, t, ShadingModel::FastPhong).image;
    const Image gr = render_model(scene, t, ShadingModel::Gouraud).image;
    fast[g] = gouraud[g] = 0.0;
    for (int y = 0; y < t.height; ++y)
      for (int x = 0; x < t.width; ++x) {
        if (phong.at(x, y, 3) == 0.0f) continue;
        ASSERT_GT(fp.at(x, y, 3), 0.0f);
        for (int c = 0; c < 3; ++c) {
          fast[g] = std::max(fast[g], double(std::abs(fp.at(x, y, c) - phong.at(x, y, c))));
          gouraud[g] = std::max(gouraud[g], double(std::abs(gr.at(x, y, c) - phong.at(x, y, c))));
        }
      }
    std::printf("grid %2d: max |fast-phong - phong| %.3g, max |gouraud - phong| %.3g\n", grids[g], fast[g],
                gouraud[g]);
    EXPECT_LT(fast[g], gouraud[g]);
  }
  for (int g = 0; g + 1 < 3; ++g) {
    std::printf("halving h: fast-phong error / %.2f, gouraud error / %.2f\n", fast[g] / fast[g + 1],
                gouraud[g] / gouraud[g + 1]);
    EXPECT_GT(fast[g] / fast[g + 1], 5.5) << "grid " << grids[g];
    // The measure tells the orders apart: the linear interpolant's error falls slower.
    EXPECT_LT(gouraud[g] / gouraud[g + 1], 5.5) << "grid " << grids[g];
  }
  EXPECT_GT(fast[2], 1e-4);  // still measurable, not rounding noise
}

}  // namespace
}  // namespace vkphong::test
