// An environment: the radiance arriving from every direction, stored as an
// equirectangular (latitude-longitude) RGB image. The one direction convention
// of the whole renderer (shaders/environment.glsl repeats it):
//   column u in [0,1) is the azimuth phi = 2 pi (u - 1/2) measured from -Z
//   towards +X, row v in [0,1] the polar angle theta = pi v from +Y (row 0 is
//   the top: the sky), so direction(u, v) = (sin theta sin phi, cos theta,
//   -sin theta cos phi). The image's centre looks along -Z.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkphong {

struct EnvironmentMap {
  int width = 0, height = 0;
  std::vector<float> rgb;  // interleaved, row 0 at the top, linear radiance

  glm::dvec3 texel(int x, int y) const {
    const float* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

// The unit direction through the centre of texel (x, y), and back.
glm::dvec3 environment_direction(double u, double v);
glm::dvec2 environment_uv(const glm::dvec3& direction);
// The exact solid angle of one texel in row y: (2 pi / W) (cos theta0 - cos theta1).
double environment_texel_solid_angle(int height, int width, int y);

// Reads an equirectangular OpenEXR (R, G, B; Y alone as grey) or Radiance
// .hdr (RGBE) file, chosen by its first bytes. The width must be 2x the height
// (within one texel) and both at least 2; every sample finite and >= 0.
// Throws Error(Io) / Error(Input) naming the path.
EnvironmentMap load_environment_map(const std::string& path);

// The built-in "neutral" studio (docs/scene-format.md, "Environment light"):
// a soft overhead key (a smooth cap of radiance 6 within ~30 degrees of +Y), a
// horizon gradient from 0.9 at the horizon to 0.6 at the zenith and a dim
// floor of 0.25 below it, all grey; width x width/2 texels.
EnvironmentMap neutral_environment(int width);
// A constant environment of radiance `value` (tests, and EXT_lights_image_based
// files without images).
EnvironmentMap constant_environment(int width, const glm::dvec3& value);

// The environment turned by `degrees` about +Y (counter-clockwise seen from
// above: what lay along -Z then lies along -X) and multiplied by `intensity`;
// resampled bilinearly, exact for multiples of 360/width degrees.
EnvironmentMap transform_environment(const EnvironmentMap& map, double degrees, double intensity);

}  // namespace vkphong
