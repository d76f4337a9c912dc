#include "bench/exact_sphere.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "bench/procedural.h"
#include "reference/lighting.h"
#include "scene/camera.h"

namespace vkphong::bench {

Image exact_sphere_image(const Scene& scene, const Camera& camera, int width, int height,
                         std::optional<SpecularModel> specular) {
  Image im;
  im.width = width;
  im.height = height;
  im.channels = {"R", "G", "B", "A"};
  im.pixels.assign(size_t(width) * height * 4, 0.0f);
  const Material& m = scene.materials.at(0);
  const glm::dvec4 eye = homogeneous_eye(camera);
  auto rows = [&](int y0, int step) {
    for (int y = y0; y < height; y += step)
      for (int x = 0; x < width; ++x) {
        const Ray ray = pixel_ray(camera, width, height, x, y);
        // |o + t d|^2 = R^2, |d| = 1: t^2 + 2 (o.d) t + |o|^2 - R^2 = 0.
        const double b = glm::dot(ray.origin, ray.direction);
        const double c = glm::dot(ray.origin, ray.origin) - kSphereRadius * kSphereRadius;
        const double disc = b * b - c;
        if (disc < 0) continue;
        const double t = -b - std::sqrt(disc);
        if (t <= 0) continue;
        reference::SurfacePoint p;
        p.position = ray.origin + t * ray.direction;
        p.normal = glm::normalize(p.position);
        const glm::dvec3 rgb = reference::shade(m, scene.lights, scene.ambient, p, eye, specular).total();
        float* px = &im.pixels[(size_t(y) * width + x) * 4];
        px[0] = float(rgb.r);
        px[1] = float(rgb.g);
        px[2] = float(rgb.b);
        px[3] = 1.0f;
      }
  };
  const int n = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i) threads.emplace_back(rows, i, n);
  for (auto& t : threads) t.join();
  return im;
}

}  // namespace vkphong::bench
