// Procedural bench scenes built in memory: a UV sphere or a torus at a chosen
// triangle count, one Phong material, N point lights (or one rectangular
// distributed light of N samples), and a camera that frames the object. The
// sphere is also described analytically so the exact surface can be shaded
// per pixel (exact_sphere.h).
#pragma once

#include <string>

#include "scene/scene.h"

namespace vkphong::bench {

enum class Shape { Sphere, Torus };

struct ProceduralSpec {
  Shape shape = Shape::Sphere;
  size_t triangles = 20000;   // target; the built mesh has the nearest count the grid allows
  int lights = 4;             // point lights on a ring in front of the object
  int samples = 0;            // > 0: instead one rect light of `samples` point samples (rounded to a k x k grid)
};

// "sphere:20000", "torus:2000", "sphere" (20,000 triangles). nullopt-like: returns false if not procedural.
bool parse_procedural(const std::string& text, ProceduralSpec& spec);
std::string describe(const ProceduralSpec& spec);  // "sphere:20000"

// Sphere: centre 0, radius 1. Torus: in the XY plane... (major 1, minor 0.4, axis tilted towards the camera).
inline constexpr double kSphereRadius = 1.0;
Scene make_procedural_scene(const ProceduralSpec& spec);

}  // namespace vkphong::bench
