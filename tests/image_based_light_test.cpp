// EXT_lights_image_based (scene/gltf_image_based_light.h) through the real
// loader, no device: a file with six 2x2 faces of distinct colours, each
// landing in its own direction of the map, the light's rotation and
// intensity, and malformed lights as one error naming the member.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_writer.h"
#include "png_data.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong::test {
namespace {

// Face f's colour (8-bit); opaque, so RGBD with D = 1: linear (c/255)^2.2.
const unsigned char kFaceColours[6][3] = {{200, 0, 0}, {0, 200, 0}, {0, 0, 200}, {200, 200, 0}, {0, 200, 200}, {200, 0, 200}};
double face_linear(int f, int c) { return std::pow(kFaceColours[f][c] / 255.0, 2.2); }

nlohmann::json ibl_light(int faces = 6, int rows = 9, int size = 2) {
  nlohmann::json coefficients = nlohmann::json::array();
  for (int k = 0; k < rows; ++k) coefficients.push_back({0.1, 0.1, 0.1});
  nlohmann::json mip = nlohmann::json::array();
  for (int f = 0; f < faces; ++f) mip.push_back(f);
  return {{"irradianceCoefficients", coefficients}, {"specularImageSize", size}, {"specularImages", {mip}}};
}

std::string write_ibl_file(const std::string& name, const nlohmann::json& light, int scene_light = 0) {
  GltfWriter w;
  w.add_mesh(grid_plane(1.0f, 1), w.add_common_material("PHONG", {0, 0, 0}, {0.5f, 0.5f, 0.5f}, {0, 0, 0}, 10.0));
  w.add_node({{"mesh", 0}});
  nlohmann::json& doc = w.json();
  for (int f = 0; f < 6; ++f) {
    std::vector<unsigned char> rgba;
    for (int p = 0; p < 4; ++p) rgba.insert(rgba.end(), {kFaceColours[f][0], kFaceColours[f][1], kFaceColours[f][2], 255});
    doc["images"].push_back({{"uri", png_data_uri(2, 2, rgba)}});
  }
  doc["extensionsUsed"].push_back("EXT_lights_image_based");
  doc["extensions"]["EXT_lights_image_based"]["lights"] = {light};
  doc["scenes"][0]["extensions"]["EXT_lights_image_based"]["light"] = scene_light;
  static const std::string dir = make_temp_dir("ibl");
  return w.write(dir + "/" + name + ".gltf");
}

// The map's texel along a direction (docs/scene-format.md's convention).
glm::dvec3 texel_towards(const EnvironmentMap& map, glm::dvec3 d) {
  d = glm::normalize(d);
  const double u = std::atan2(d.x, -d.z) / (2.0 * 3.14159265358979323846) + 0.5;
  const double v = std::acos(d.y) / 3.14159265358979323846;
  return map.texel(std::min(int(u * map.width), map.width - 1), std::min(int(v * map.height), map.height - 1));
}

const glm::dvec3 kFaceDirections[6] = {{1, 0.3, 0.2}, {-1, 0.3, 0.2}, {0.2, 1, 0.3}, {0.2, -1, 0.3}, {0.3, 0.2, 1}, {0.3, 0.2, -1}};

TEST(ImageBasedLight, EachCubeFaceLightsItsOwnDirections) {
  const Scene scene = load_gltf(write_ibl_file("faces", ibl_light()));
  ASSERT_TRUE(scene.environment);
  EXPECT_EQ(scene.environment_light, 0);
  EXPECT_EQ(scene.environment->width, 8);  // 4 x specularImageSize
  EXPECT_EQ(scene.environment->height, 4);
  for (int f = 0; f < 6; ++f) {
    const glm::dvec3 t = texel_towards(*scene.environment, kFaceDirections[f]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], face_linear(f, c), 1e-6) << "face " << f << " channel " << c;
  }
  for (const std::string& w : scene.warnings) EXPECT_EQ(w.find("EXT_lights_image_based"), std::string::npos) << w;
}

// rotation turns the cube into the world: a quarter turn about +Y takes -Z
// to -X (docs/scene-format.md), so the -Z face lights -X; intensity scales.
TEST(ImageBasedLight, RotationAndIntensityApply) {
  nlohmann::json light = ibl_light();
  light["rotation"] = {0.0, std::sqrt(0.5), 0.0, std::sqrt(0.5)};
  light["intensity"] = 2.0;
  const Scene scene = load_gltf(write_ibl_file("turned", light));
  ASSERT_TRUE(scene.environment);
  const glm::dvec3 t = texel_towards(*scene.environment, {-1, 0.2, 0.3});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], 2.0 * face_linear(5, c), 1e-6) << c;
}

TEST(ImageBasedLight, MalformedLightsAreOneErrorNamingTheMember) {
  nlohmann::json bad_image = ibl_light();
  bad_image["specularImages"][0][3] = 9;
  nlohmann::json negative = ibl_light();
  negative["intensity"] = -1.0;
  const std::pair<std::string, std::string> cases[] = {
      {write_ibl_file("five", ibl_light(5)), "specularImages[0]: expected 6 entries"},
      {write_ibl_file("eight", ibl_light(6, 8)), "irradianceCoefficients: expected 9 entries"},
      {write_ibl_file("size", ibl_light(6, 9, 4)), "not specularImageSize 4"},
      {write_ibl_file("odd", ibl_light(6, 9, 3)), "specularImageSize: expected a power of two"},
      {write_ibl_file("image", bad_image), "specularImages[0][3]: images[9] does not exist"},
      {write_ibl_file("negative", negative), "intensity: must be >= 0"},
      {write_ibl_file("index", ibl_light(), 1), "EXT_lights_image_based.light: expected the index"},
  };
  for (const auto& [path, message] : cases) {
    try {
      load_gltf(path);
      ADD_FAILURE() << message << ": loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input);
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vkphong::test
