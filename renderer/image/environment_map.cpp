#include "image/environment_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "image/exr.h"
#include "util/error.h"

// Radiance .hdr through Debian's libstb-dev, compiled here for HDR only and
// with internal linkage (the tests' own stb_image cannot clash with it).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_HDR
#define STBI_NO_STDIO
#include <stb_image.h>
#include "util/math_constants.h"

namespace vkphong {
namespace {


std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(ErrorKind::Io, "cannot open environment '" + path + "'");
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

EnvironmentMap from_exr(const std::string& path) {
  Image image = read_exr(path);
  int r = image.channel_index("R"), g = image.channel_index("G"), b = image.channel_index("B");
  int y = image.channel_index("Y");
  if ((r < 0 || g < 0 || b < 0) && y < 0)
    fail(ErrorKind::Input, "environment '" + path + "' has neither R, G, B nor Y channels");
  if (r < 0 || g < 0 || b < 0) r = g = b = y;
  EnvironmentMap map{image.width, image.height, {}};
  map.rgb.resize(static_cast<size_t>(map.width) * map.height * 3);
  for (int row = 0; row < map.height; ++row)
    for (int x = 0; x < map.width; ++x) {
      float* p = &map.rgb[(static_cast<size_t>(row) * map.width + x) * 3];
      p[0] = image.at(x, row, r), p[1] = image.at(x, row, g), p[2] = image.at(x, row, b);
    }
  return map;
}

EnvironmentMap from_hdr(const std::string& path, const std::vector<unsigned char>& bytes) {
  int w = 0, h = 0, comp = 0;
  float* p = stbi_loadf_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &comp, 3);
  if (!p) fail(ErrorKind::Input, "environment '" + path + "' is not a readable Radiance .hdr: " + stbi_failure_reason());
  EnvironmentMap map{w, h, std::vector<float>(p, p + static_cast<size_t>(w) * h * 3)};
  stbi_image_free(p);
  return map;
}

void check_map(const std::string& path, const EnvironmentMap& map) {
  if (map.height < 2 || std::abs(map.width - 2 * map.height) > 1)
    fail(ErrorKind::Input, "environment '" + path + "' is " + std::to_string(map.width) + "x" +
                               std::to_string(map.height) + ", not an equirectangular 2:1 image");
  for (float v : map.rgb)
    if (!std::isfinite(v) || v < 0.0f)
      fail(ErrorKind::Input, "environment '" + path + "' has a negative or non-finite texel");
}

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

glm::dvec3 environment_direction(double u, double v) {
  double phi = 2.0 * kPi * (u - 0.5), theta = kPi * v;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec2 environment_uv(const glm::dvec3& d) {
  double phi = std::atan2(d.x, -d.z);
  double theta = std::acos(std::clamp(d.y, -1.0, 1.0));
  return {phi / (2.0 * kPi) + 0.5, theta / kPi};
}

double environment_texel_solid_angle(int height, int width, int y) {
  return 2.0 * kPi / width * (std::cos(kPi * y / height) - std::cos(kPi * (y + 1) / height));
}

EnvironmentMap load_environment_map(const std::string& path) {
  std::vector<unsigned char> bytes = read_bytes(path);
  static const unsigned char kExrMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  EnvironmentMap map;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), kExrMagic, 4) == 0)
    map = from_exr(path);
  else if (bytes.size() >= 2 && bytes[0] == '#' && bytes[1] == '?')
    map = from_hdr(path, bytes);
  else
    fail(ErrorKind::Input, "environment '" + path + "' is neither OpenEXR nor Radiance .hdr");
  check_map(path, map);
  return map;
}

EnvironmentMap neutral_environment(int width) {
  EnvironmentMap map{width, width / 2, {}};
  map.rgb.resize(static_cast<size_t>(map.width) * map.height * 3);
  for (int y = 0; y < map.height; ++y) {
    double cos_theta = environment_direction(0.5, (y + 0.5) / map.height).y;
    double sky = 0.9 - 0.3 * cos_theta;                                        // horizon 0.9, zenith 0.6
    double key = 6.0 * smoothstep(std::cos(30.0 * kPi / 180.0), 1.0, cos_theta);  // the overhead softbox
    double floor = 0.25;
    double value = cos_theta >= 0.0 ? sky + key : floor + (sky - floor) * smoothstep(-0.05, 0.0, cos_theta);
    for (int x = 0; x < map.width; ++x)
      for (int c = 0; c < 3; ++c) map.rgb[(static_cast<size_t>(y) * map.width + x) * 3 + c] = static_cast<float>(value);
  }
  return map;
}

EnvironmentMap constant_environment(int width, const glm::dvec3& value) {
  EnvironmentMap map{width, width / 2, {}};
  map.rgb.resize(static_cast<size_t>(map.width) * map.height * 3);
  for (size_t i = 0; i < map.rgb.size(); ++i) map.rgb[i] = static_cast<float>(value[static_cast<int>(i % 3)]);
  return map;
}

EnvironmentMap transform_environment(const EnvironmentMap& map, double degrees, double intensity) {
  EnvironmentMap out = map;
  // Rotating by +degrees moves azimuth phi to phi - degrees: out(u) = map(u + degrees/360).
  double shift = degrees / 360.0 * map.width;
  shift -= std::floor(shift / map.width) * map.width;
  int whole = static_cast<int>(std::floor(shift));
  double frac = shift - whole;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      glm::dvec3 a = map.texel((x + whole) % map.width, y), b = map.texel((x + whole + 1) % map.width, y);
      glm::dvec3 v = ((1.0 - frac) * a + frac * b) * intensity;
      float* p = &out.rgb[(static_cast<size_t>(y) * map.width + x) * 3];
      p[0] = static_cast<float>(v.x), p[1] = static_cast<float>(v.y), p[2] = static_cast<float>(v.z);
    }
  return out;
}

}  // namespace vkphong
