#include "scene/gltf_image_based_light.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "scene/image_decode.h"
#include "util/error.h"
#include "util/math_constants.h"

namespace vkphong {

namespace {

constexpr const char* kIblExtension = "EXT_lights_image_based";
constexpr int kIblMaxEquirectWidth = 1024;  // the prefilter reads at most 256 across (environment_pass.h)

const tinygltf::Value& ibl_member(const tinygltf::Value& object, const char* key, const std::string& where) {
  if (!object.IsObject() || !object.Has(key)) fail(ErrorKind::Input, where + "." + key + ": missing");
  return object.Get(key);
}

double ibl_number(const tinygltf::Value& v, const std::string& where) {
  if (!v.IsNumber()) fail(ErrorKind::Input, where + ": expected a number");
  const double x = v.GetNumberAsDouble();
  if (!std::isfinite(x)) fail(ErrorKind::Input, where + ": not a finite number");
  return x;
}

const tinygltf::Value& ibl_array(const tinygltf::Value& v, size_t count, const std::string& where) {
  if (!v.IsArray()) fail(ErrorKind::Input, where + ": expected an array");
  if (count > 0 && v.ArrayLen() != count)
    fail(ErrorKind::Input, where + ": expected " + std::to_string(count) + " entries, found " + std::to_string(v.ArrayLen()));
  return v;
}

// One face as linear RGB: a 4-channel PNG is RGBD (rgb^2.2 / alpha, as the
// extension's Babylon.js defines it), anything else LDR sRGB.
std::vector<float> ibl_face(const tinygltf::Model& model, int index, int size, const SceneFolder& folder,
                            const ImageLimits& limits, const std::string& where) {
  if (index < 0 || size_t(index) >= model.images.size())
    fail(ErrorKind::Input, where + ": images[" + std::to_string(index) + "] does not exist");
  const std::vector<unsigned char> bytes = gltf_image_bytes(model, index, folder, limits);
  const ImageFormat format = sniff_image(bytes.data(), bytes.size());
  if (!decodable(format)) fail(ErrorKind::Input, where + ": images[" + std::to_string(index) + "] is " + image_format_name(format));
  DecodedImage img;
  try {
    img = decode_image_bytes(bytes.data(), bytes.size(), limits.max_pixels);
  } catch (const Error& e) {
    fail(e.kind(), where + ": images[" + std::to_string(index) + "]: " + e.what());
  }
  if (img.width != size || img.height != size)
    fail(ErrorKind::Input, where + ": images[" + std::to_string(index) + "] is " + std::to_string(img.width) + "x" +
                               std::to_string(img.height) + ", not specularImageSize " + std::to_string(size) + " square");
  const bool rgbd = format == ImageFormat::Png && bytes.size() > 25 && (bytes[25] == 4 || bytes[25] == 6);  // IHDR colour type
  std::vector<float> rgb(size_t(size) * size * 3);
  for (size_t p = 0; p < size_t(size) * size; ++p) {
    const double d = rgbd ? img.rgba[p * 4 + 3] / 255.0 : 1.0;
    for (int c = 0; c < 3; ++c) {
      const double s = img.rgba[p * 4 + c] / 255.0;
      const double linear = rgbd ? std::pow(s, 2.2) : (s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
      rgb[p * 3 + c] = d > 0.0 ? float(linear / d) : 0.0f;
    }
  }
  return rgb;
}

std::shared_ptr<const EnvironmentMap> ibl_light(const tinygltf::Model& model, const tinygltf::Value& light,
                                                const std::string& where, const SceneFolder& folder,
                                                const ImageLimits& limits) {
  const tinygltf::Value& coefficients = ibl_array(ibl_member(light, "irradianceCoefficients", where), 9,
                                                  where + ".irradianceCoefficients");
  for (int k = 0; k < 9; ++k) {
    const std::string at = where + ".irradianceCoefficients[" + std::to_string(k) + "]";
    const tinygltf::Value& row = ibl_array(coefficients.Get(k), 3, at);
    for (int c = 0; c < 3; ++c) ibl_number(row.Get(c), at + "[" + std::to_string(c) + "]");
  }
  const double size = ibl_number(ibl_member(light, "specularImageSize", where), where + ".specularImageSize");
  if (!(size >= 1 && size <= 16384) || size != std::floor(size) || (int(size) & (int(size) - 1)) != 0)
    fail(ErrorKind::Input, where + ".specularImageSize: expected a power of two up to 16384");
  const tinygltf::Value& mips = ibl_array(ibl_member(light, "specularImages", where), 0, where + ".specularImages");
  if (mips.ArrayLen() == 0) fail(ErrorKind::Input, where + ".specularImages: no mip");
  std::vector<std::vector<float>> faces;
  for (size_t m = 0; m < mips.ArrayLen(); ++m) {  // every mip's count and indices checked; the first one read
    const std::string at = where + ".specularImages[" + std::to_string(m) + "]";
    const tinygltf::Value& mip = ibl_array(mips.Get(int(m)), 6, at);
    for (int f = 0; f < 6; ++f) {
      const tinygltf::Value& index = mip.Get(f);
      const std::string face = at + "[" + std::to_string(f) + "]";
      if (!index.IsInt()) fail(ErrorKind::Input, face + ": expected an image index");
      if (index.Get<int>() < 0 || size_t(index.Get<int>()) >= model.images.size())
        fail(ErrorKind::Input, face + ": images[" + std::to_string(index.Get<int>()) + "] does not exist");
      if (m == 0) faces.push_back(ibl_face(model, index.Get<int>(), int(size), folder, limits, face));
    }
  }
  double intensity = 1.0;
  if (light.Has("intensity")) intensity = ibl_number(light.Get("intensity"), where + ".intensity");
  if (intensity < 0.0) fail(ErrorKind::Input, where + ".intensity: must be >= 0");
  glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
  if (light.Has("rotation")) {
    const tinygltf::Value& r = ibl_array(light.Get("rotation"), 4, where + ".rotation");
    double q[4];
    for (int i = 0; i < 4; ++i) q[i] = ibl_number(r.Get(i), where + ".rotation[" + std::to_string(i) + "]");
    rotation = glm::dquat(q[3], q[0], q[1], q[2]);  // glTF's order is x, y, z, w
    const double length = glm::length(rotation);
    if (!(length > 0.5 && length < 2.0)) fail(ErrorKind::Input, where + ".rotation: not a unit quaternion");
    rotation /= length;
  }
  // The map's direction d sees the cube's direction rotation^-1 d.
  EnvironmentMap map = equirect_from_cube_faces(faces, int(size), std::clamp(4 * int(size), 8, kIblMaxEquirectWidth),
                                                glm::inverse(rotation), intensity);
  return std::make_shared<const EnvironmentMap>(std::move(map));
}

}  // namespace

EnvironmentMap equirect_from_cube_faces(const std::vector<std::vector<float>>& faces, int size, int width,
                                        const glm::dquat& turn, double scale) {
  EnvironmentMap map;
  map.width = width;
  map.height = width / 2;
  map.rgb.resize(size_t(map.width) * map.height * 3);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      // docs/scene-format.md's directions: u the azimuth from -Z towards +X, v the angle from +Y.
      const double phi = 2.0 * kPi * ((x + 0.5) / map.width - 0.5), theta = kPi * (y + 0.5) / map.height;
      const glm::dvec3 d = turn * glm::dvec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      const glm::dvec3 a = glm::abs(d);
      int face;
      double sc, tc, ma;  // the OpenGL cube-map table: face, s and t (t down the image), major axis
      if (a.x >= a.y && a.x >= a.z) face = d.x > 0 ? 0 : 1, sc = d.x > 0 ? -d.z : d.z, tc = -d.y, ma = a.x;
      else if (a.y >= a.z) face = d.y > 0 ? 2 : 3, sc = d.x, tc = d.y > 0 ? d.z : -d.z, ma = a.y;
      else face = d.z > 0 ? 4 : 5, sc = d.z > 0 ? d.x : -d.x, tc = -d.y, ma = a.z;
      const int s = std::clamp(int((sc / ma + 1.0) * 0.5 * size), 0, size - 1);
      const int t = std::clamp(int((tc / ma + 1.0) * 0.5 * size), 0, size - 1);
      for (int c = 0; c < 3; ++c)
        map.rgb[(size_t(y) * map.width + x) * 3 + c] = float(scale * faces[size_t(face)][(size_t(t) * size + s) * 3 + c]);
    }
  return map;
}

std::vector<std::shared_ptr<const EnvironmentMap>> read_image_based_lights(const tinygltf::Model& model,
                                                                           const SceneFolder& folder,
                                                                           const ImageLimits& limits) {
  std::vector<std::shared_ptr<const EnvironmentMap>> out;
  auto it = model.extensions.find(kIblExtension);
  if (it == model.extensions.end()) return out;
  const std::string where = std::string("extensions.") + kIblExtension;
  const tinygltf::Value& lights = ibl_array(ibl_member(it->second, "lights", where), 0, where + ".lights");
  for (size_t i = 0; i < lights.ArrayLen(); ++i)
    out.push_back(ibl_light(model, lights.Get(int(i)), where + ".lights[" + std::to_string(i) + "]", folder, limits));
  return out;
}

int scene_image_based_light(const tinygltf::Model& model, int scene, size_t count) {
  if (scene < 0 || size_t(scene) >= model.scenes.size()) return -1;
  const auto& ext = model.scenes[size_t(scene)].extensions;
  auto it = ext.find(kIblExtension);
  if (it == ext.end()) return -1;
  const std::string where = "scenes[" + std::to_string(scene) + "].extensions." + kIblExtension + ".light";
  const tinygltf::Value& v = ibl_member(it->second, "light", "scenes[" + std::to_string(scene) + "].extensions." + kIblExtension);
  if (!v.IsInt() || v.Get<int>() < 0 || size_t(v.Get<int>()) >= count)
    fail(ErrorKind::Input, where + ": expected the index of one of the file's " + std::to_string(count) + " lights");
  return v.Get<int>();
}

}  // namespace vkphong
