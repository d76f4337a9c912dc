// Every row of the numeric-extremes table (docs/lighting.md) at fp16, fp32 and
// fp64 under every shading model (kAllShadingModels): the image (beauty and every AOV layer)
// never holds a NaN, an Inf or a negative value, and where the extreme has a
// closed-form answer the fp32 Phong render matches the reference.
#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "device_fixture.h"
#include "plane_scene.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

json point_light(double intensity, const json& extras = nullptr) {
  json l = {{"type", "point"}, {"intensity", intensity}};
  if (!extras.is_null()) l["extras"] = extras;
  return l;
}
json at(double x, double y, double z) { return {{"translation", {x, y, z}}}; }

PlaneSetup base(double shininess = 20.0, const json& extras = nullptr) {
  PlaneSetup s;
  s.width = 48;
  s.height = 36;
  s.material = common_material("PHONG", {0.1f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, shininess, extras);
  s.ambient = {0.2, 0.2, 0.2};
  return s;
}

struct Extreme {
  const char* name;
  std::function<PlaneSetup()> make;
  bool exact;  // the fp32 Phong render must match the reference (1e-4 relative)
};

// A directional light whose direction of travel is `d` (the node's -Z turned onto d).
json directional_node(glm::dvec3 d) {
  d = glm::normalize(d);
  const glm::dvec3 from(0, 0, -1);
  glm::dvec3 axis = glm::cross(from, d);
  double s = glm::length(axis), c = glm::dot(from, d);
  if (s < 1e-15) return c > 0 ? json::object() : json{{"rotation", {1.0, 0.0, 0.0, 0.0}}};
  axis /= s;
  double half = std::atan2(s, c) / 2.0;
  return {{"rotation", {axis.x * std::sin(half), axis.y * std::sin(half), axis.z * std::sin(half), std::cos(half)}}};
}

std::vector<Extreme> extremes() {
  std::vector<Extreme> e;
  for (double n : {0.0, 1.0, 1e3, 1e6})
    e.push_back({n == 0 ? "shininess 0" : n == 1 ? "shininess 1" : n == 1e3 ? "shininess 1e3" : "shininess 1e6", [n] {
                   PlaneSetup s = base(n);
                   s.lights.push_back({point_light(2.0), at(0.3, 0.2, 1.0)});
                   return s;
                 }, true});
  e.push_back({"light on the surface", [] {
                 PlaneSetup s = base();
                 s.lights.push_back({point_light(1.0), at(0.2, 0.1, 0.0)});
                 return s;
               }, false});  // the point under the light is clamped; neighbours see a grazing light
  e.push_back({"light 1e-7 above the surface", [] {
                 PlaneSetup s = base();
                 s.lights.push_back({point_light(1.0), at(0.2, 0.1, 1e-7)});
                 return s;
               }, false});
  e.push_back({"custom attenuation a0 = a1 = 0 near the light", [] {
                 PlaneSetup s = base();
                 s.lights.push_back({point_light(1.0, {{"attenuation", {0.0, 0.0, 1.0}}}), at(0.0, 0.0, 1e-6)});
                 return s;
               }, false});
  e.push_back({"grazing light, N.L = 1e-4", [] {
                 PlaneSetup s = base(2.0);
                 s.tilted_normals = false;
                 s.lights.push_back({{{"type", "directional"}, {"intensity", 3.0}}, directional_node({-1.0, 0.0, -1e-4})});
                 return s;
               }, true});
  e.push_back({"L = -V (light straight behind the surface, Blinn)", [] {
                 PlaneSetup s = base();
                 s.material["extensions"]["KHR_materials_common"]["technique"] = "BLINN";
                 s.lights.push_back({point_light(1.0), at(0.0, 0.0, -2.5)});
                 return s;
               }, true});
  for (double eta : {1.0 - 1e-7, 1.0, 1.0 + 1e-7})
    e.push_back({eta < 1 ? "eta2/eta1 = 1 - 1e-7" : eta > 1 ? "eta2/eta1 = 1 + 1e-7" : "eta2/eta1 = 1", [eta] {
                   PlaneSetup s = base(20.0, {{"kt", 0.5}, {"nt", 3.0}, {"eta", {1.0, eta}}});
                   s.lights.push_back({point_light(3.0), at(0.1, 0.1, 1.0)});
                   s.lights.push_back({point_light(20.0), at(0.0, 0.0, -5.0)});
                   return s;
                 }, true});
  e.push_back({"huge Warn exponent, points outside the cone", [] {
                 PlaneSetup s = base();
                 json spot = {{"type", "spot"}, {"intensity", 5.0}, {"spot", {{"outerConeAngle", 1.5}}},
                              {"extras", {{"spotExponent", 1e6}}}};
                 s.lights.push_back({spot, at(0.0, 0.0, 1.0)});
                 return s;
               }, true});
  e.push_back({"HDR intensity 1e30", [] {
                 PlaneSetup s = base();
                 s.lights.push_back({point_light(1e30), at(0.3, 0.2, 1.0)});
                 return s;
               }, true});
  return e;
}

class ExtremesTest : public DeviceTest {};

void expect_sane(const Image& img, const std::string& what) {
  // Normals may be negative; every other channel must be finite and >= 0.
  size_t nonfinite = 0, negative = 0;
  const size_t nc = img.channels.size();
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    const float v = img.pixels[i];
    if (!std::isfinite(v)) ++nonfinite;
    else if (v < 0.0f && img.channels[i % nc].rfind("normal.", 0) != 0) ++negative;
  }
  EXPECT_EQ(nonfinite, 0u) << what;
  EXPECT_EQ(negative, 0u) << what;
}

TEST_F(ExtremesTest, EveryExtremeIsFiniteAndNonNegativeAtEveryPrecisionAndModel) {
  const std::string dir = make_temp_dir("extremes");
  for (const Extreme& x : extremes()) {
    PlaneSetup s = x.make();
    Scene scene = load_gltf(write_plane_scene(s, dir + "/x.gltf"));
    for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64})
      for (ShadingModel m : kAllShadingModels) {
        RenderSettings settings;
        settings.width = s.width;
        settings.height = s.height;
        settings.shading = m;
        settings.precision = p;
        settings.aov = true;
        RenderResult r = render(scene, settings);
        const std::string what = std::string(x.name) + ", " + to_string(p) + ", " + to_string(m);
        expect_sane(r.image, what);
        if (x.exact && p == Precision::Fp32 && m == ShadingModel::Phong) {
          double worst = 0.0;
          for (const PixelReference& ref : phong_reference(scene, s)) {
            const glm::dvec3 want = ref.terms.total();
            for (int c = 0; c < 3; ++c) {
              const double got = r.image.at(ref.x, ref.y, c);
              // Values past the float range are clamped to the largest float.
              const double w = std::min(want[c], double(std::numeric_limits<float>::max()));
              worst = std::max(worst, std::abs(got - w) / std::max(w, 1e-3));
            }
          }
          EXPECT_LT(worst, 1e-4) << what;
        }
      }
  }
}

TEST_F(ExtremesTest, TransmissionIsContinuousThroughEtaOne) {
  const std::string dir = make_temp_dir("eta");
  std::vector<Image> images;
  for (double eta : {1.0 - 1e-6, 1.0, 1.0 + 1e-6}) {
    PlaneSetup s = base(20.0, {{"kt", 0.5}, {"nt", 3.0}, {"eta", {1.0, eta}}});
    s.lights.push_back({point_light(20.0), at(0.0, 0.0, -5.0)});
    Scene scene = load_gltf(write_plane_scene(s, dir + "/eta.gltf"));
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.aov = true;
    images.push_back(render(scene, settings).image);
  }
  const int t = images[0].channel_index("transmitted.R");
  double transmitted = 0.0, jump = 0.0;
  for (int y = 0; y < images[0].height; ++y)
    for (int x = 0; x < images[0].width; ++x) {
      transmitted = std::max(transmitted, double(images[1].at(x, y, t)));
      for (int k : {0, 2}) jump = std::max(jump, double(std::abs(images[k].at(x, y, t) - images[1].at(x, y, t))));
    }
  EXPECT_GT(transmitted, 1e-3) << "the term must be visible for the test to mean anything";
  EXPECT_LT(jump, 1e-4 * transmitted);
}

TEST_F(ExtremesTest, SceneScaleLeavesTheImageUnchanged) {
  // Geometry, camera and lights scaled by s; custom attenuation rescaled so
  // f(d) is the same function of d/s: [a0, a1/s, a2/s^2].
  const std::string dir = make_temp_dir("scale");
  auto render_at = [&](double scale, Precision p) {
    PlaneSetup s = base();
    s.scale = scale;
    const glm::dvec3 a(0.2, 0.3, 0.5);
    s.lights.push_back({point_light(2.0, {{"attenuation", {a.x, a.y / scale, a.z / (scale * scale)}}}),
                        at(0.3 * scale, 0.2 * scale, 1.0 * scale)});
    s.lights.push_back({{{"type", "directional"}, {"intensity", 0.3}}, directional_node({0.2, -0.1, -1.0})});
    Scene scene = load_gltf(write_plane_scene(s, dir + "/scaled.gltf"));
    RenderSettings settings;
    settings.width = s.width;
    settings.height = s.height;
    settings.precision = p;
    return render(scene, settings).image;
  };
  for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    const Image unit = render_at(1.0, p);
    for (double scale : {1e-4, 1e-2, 1e2, 1e4}) {
      const Image scaled = render_at(scale, p);
      double worst = 0.0;
      size_t coverage_changes = 0;
      for (int y = 0; y < unit.height; ++y)
        for (int x = 0; x < unit.width; ++x) {
          if (unit.at(x, y, 3) != scaled.at(x, y, 3)) { ++coverage_changes; continue; }
          for (int c = 0; c < 3; ++c)
            worst = std::max(worst, double(std::abs(unit.at(x, y, c) - scaled.at(x, y, c))) /
                                        std::max(double(unit.at(x, y, c)), 1e-3));
        }
      std::printf("%s scale %g: max relative change %.3g, %zu edge pixels changed coverage\n", to_string(p), scale,
                  worst, coverage_changes);
      expect_sane(scaled, std::string(to_string(p)) + " scale");
      if (p == Precision::Fp16) continue;  // measured, not required: fp16 is where this breaks (docs/lighting.md)
      EXPECT_LT(worst, 1e-4) << to_string(p) << " scale " << scale;
      EXPECT_LE(coverage_changes, size_t(unit.width)) << "only pixels on the square's edge may flip";
    }
  }
}

}  // namespace
}  // namespace vkphong::test
