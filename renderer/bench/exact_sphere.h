// The exact-sphere reference: for every pixel, the ray through its centre
// (camera.h pixel_ray) is intersected with the analytic sphere (centre 0,
// radius kSphereRadius) in double precision, and the CPU reference model
// (reference::shade, double) is evaluated at the hit point with the true
// normal. This is the CPU path, on all hardware threads, not a compute shader.
#pragma once

#include <optional>

#include "image/image.h"
#include "scene/scene.h"

namespace vkphong::bench {

// R, G, B, A (A = 1 where the ray hits the sphere). Uses scene.materials[0],
// scene.lights and scene.ambient.
Image exact_sphere_image(const Scene& scene, const Camera& camera, int width, int height,
                         std::optional<SpecularModel> specular);

}  // namespace vkphong::bench
