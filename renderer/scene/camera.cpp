#include "scene/camera.h"

#include <algorithm>
#include <cmath>

namespace vkphong {

double effective_aspect(const Camera& camera, int width, int height) {
  return camera.aspect_ratio > 0.0 ? camera.aspect_ratio : double(width) / double(height);
}

glm::dmat4 view_matrix(const Camera& camera) { return glm::inverse(camera.camera_to_world); }

glm::dmat4 projection_matrix(const Camera& camera, double aspect) {
  glm::dmat4 p(0.0);  // p[column][row]
  const double n = camera.znear, f = camera.zfar;
  if (camera.projection == Camera::Projection::Perspective) {
    const double t = std::tan(camera.yfov / 2.0);
    p[0][0] = 1.0 / (aspect * t);
    p[1][1] = -1.0 / t;  // Vulkan's y points down
    p[2][3] = -1.0;      // w = -z_eye, the distance along the view axis
    if (f > 0.0) {       // depth = 1 at z = -n, 0 at z = -f
      p[2][2] = n / (f - n);
      p[3][2] = n * f / (f - n);
    } else {             // infinite far plane: depth = n / distance
      p[3][2] = n;
    }
  } else {
    p[0][0] = 1.0 / camera.xmag;
    p[1][1] = -1.0 / camera.ymag;
    p[2][2] = 1.0 / (f - n);  // depth = (f + z) / (f - n)
    p[3][2] = f / (f - n);
    p[3][3] = 1.0;
  }
  return p;
}

Ray pixel_ray(const Camera& camera, int width, int height, int x, int y) {
  const double ndc_x = 2.0 * (x + 0.5) / width - 1.0;
  const double ndc_y = 2.0 * (y + 0.5) / height - 1.0;  // -1 is the top row
  glm::dvec3 origin_cam(0.0), dir_cam(0.0, 0.0, -1.0);
  if (camera.projection == Camera::Projection::Perspective) {
    const double t = std::tan(camera.yfov / 2.0);
    dir_cam = glm::dvec3(ndc_x * effective_aspect(camera, width, height) * t, -ndc_y * t, -1.0);
  } else {
    origin_cam = glm::dvec3(ndc_x * camera.xmag, -ndc_y * camera.ymag, 0.0);
  }
  const glm::dmat4& m = camera.camera_to_world;
  Ray r;
  r.origin = glm::dvec3(m * glm::dvec4(origin_cam, 1.0));
  r.direction = glm::normalize(glm::dvec3(m * glm::dvec4(dir_cam, 0.0)));
  return r;
}

Camera framing_camera(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max, double aspect) {
  const glm::dvec3 centre = 0.5 * (bounds_min + bounds_max);
  double radius = 0.5 * glm::length(bounds_max - bounds_min);
  if (!(radius > 0.0) || !std::isfinite(radius)) radius = 1.0;
  Camera c;
  c.name = "vkphong framing camera";
  c.synthesized = true;
  c.yfov = kFramingYfov;
  // The sphere is centred on the view axis, so its outline is a circle of
  // radius tan(asin(radius / distance)) on the image plane at distance 1: make
  // that (1 - margin) times the shorter half-extent, tan(yfov/2) x min(aspect, 1).
  const double fit = (1.0 - kFramingMargin) * std::tan(c.yfov / 2.0) * std::min(aspect, 1.0);
  const double distance = radius * std::sqrt(1.0 + fit * fit) / fit;
  // Camera frame: back (+Z local) points from the centre to the eye, tilted up
  // by the elevation about the world X axis, which stays the image's right.
  const double e = kFramingElevation;
  const glm::dvec3 right(1.0, 0.0, 0.0), up(0.0, std::cos(e), -std::sin(e)), back(0.0, std::sin(e), std::cos(e));
  c.camera_to_world = glm::dmat4(glm::dvec4(right, 0.0), glm::dvec4(up, 0.0), glm::dvec4(back, 0.0),
                                 glm::dvec4(centre + distance * back, 1.0));
  c.znear = std::max(0.5 * (distance - radius), 1e-6 * distance);
  c.zfar = 0.0;
  return c;
}

}  // namespace vkphong
