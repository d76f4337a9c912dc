// A square facing a camera on +Z, written as glTF with any material and lights:
// the closed-form scene of the lighting-model tests. The reference for a pixel
// is the CPU model at the ray hit with the barycentrically interpolated normal.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_writer.h"
#include "reference/lighting.h"
#include "scene/scene.h"

namespace vkphong::test {

struct PlaneSetup {
  int width = 64, height = 48;
  double scale = 1.0;                 // multiplies every length: mesh, camera, lights
  double camera_distance = 2.5;
  double yfov = 0.9;
  int grid = 3;
  bool tilted_normals = true;         // normals lean away from the centre
  bool reversed_winding = false;      // the square's front face points away from the camera
  nlohmann::json material;            // a glTF material object
  // Each light: its KHR_lights_punctual definition and its node (without the extension).
  std::vector<std::pair<nlohmann::json, nlohmann::json>> lights;
  glm::dvec3 ambient{0.0};
};

TestMesh plane_mesh(const PlaneSetup& s);
std::string write_plane_scene(const PlaneSetup& s, const std::string& path);

// The triangle of `mesh` holding p (its x, y) and p's barycentrics.
struct TriangleHit {
  uint32_t tri[3];
  glm::dvec3 bary;
};
TriangleHit locate(const TestMesh& mesh, const glm::dvec3& p);

struct PixelReference {
  int x, y;
  reference::LightingTerms terms;
  glm::dvec3 normal;  // the shaded normal
  double depth;       // along the view axis
};
// The reference at every pixel whose ray hits the square at least `margin`
// (in units of the square's half size) inside its edges, with Phong shading.
std::vector<PixelReference> phong_reference(const Scene& scene, const PlaneSetup& s, double margin = 0.03,
                                            std::optional<SpecularModel> specular = std::nullopt);

}  // namespace vkphong::test
