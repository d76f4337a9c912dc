#include "plane_scene.h"

#include <cmath>

#include "scene/camera.h"

namespace vkphong::test {

TestMesh plane_mesh(const PlaneSetup& s) {
  TestMesh m = grid_plane(float(s.scale), s.grid);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i] / float(s.scale);
    m.normals[i] = s.tilted_normals ? glm::normalize(glm::vec3(0.35f * p.x, 0.35f * p.y, 1.0f)) : glm::vec3(0, 0, 1);
  }
  if (s.reversed_winding) {  // the front face and its normals point away from the camera (-Z)
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    for (glm::vec3& n : m.normals) n = -n;
  }
  return m;
}

std::string write_plane_scene(const PlaneSetup& s, const std::string& path) {
  GltfWriter w;
  int material = s.material.is_null() ? -1 : w.add_material(s.material);
  w.add_node({{"mesh", w.add_mesh(plane_mesh(s), material)}});
  for (const auto& [light, node] : s.lights) {
    nlohmann::json n = node;
    n["extensions"] = {{"KHR_lights_punctual", {{"light", w.add_light(light)}}}};
    w.add_node(n);
  }
  w.json()["cameras"] = {{{"type", "perspective"},
                          {"perspective", {{"yfov", s.yfov}, {"znear", 0.1 * s.scale},
                                           {"aspectRatio", double(s.width) / s.height}}}}};
  w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, s.camera_distance * s.scale}}});
  w.set_scene_extras({{"ambient", {s.ambient.x, s.ambient.y, s.ambient.z}}});
  return w.write(path);
}

TriangleHit locate(const TestMesh& mesh, const glm::dvec3& p) {
  TriangleHit best{};
  double best_min = -1e300;
  for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const uint32_t* tri = &mesh.indices[3 * t];
    glm::dvec2 a(mesh.positions[tri[0]]), b(mesh.positions[tri[1]]), c(mesh.positions[tri[2]]), q(p);
    double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    double l1 = ((b.x - q.x) * (c.y - q.y) - (c.x - q.x) * (b.y - q.y)) / area;
    double l2 = ((c.x - q.x) * (a.y - q.y) - (a.x - q.x) * (c.y - q.y)) / area;
    double l3 = 1.0 - l1 - l2;
    double mn = std::min({l1, l2, l3});
    if (mn > best_min) {
      best_min = mn;
      best = {{tri[0], tri[1], tri[2]}, {l1, l2, l3}};
    }
  }
  return best;
}

std::vector<PixelReference> phong_reference(const Scene& scene, const PlaneSetup& s, double margin,
                                            std::optional<SpecularModel> specular) {
  const TestMesh mesh = plane_mesh(s);
  const Camera& camera = scene.cameras.at(0);
  const Material& material = scene.materials.at(scene.primitives.at(0).material);
  std::vector<PixelReference> out;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      Ray ray = pixel_ray(camera, s.width, s.height, x, y);
      const double t = -ray.origin.z / ray.direction.z;
      const glm::dvec3 p = ray.origin + t * ray.direction;
      if (std::abs(p.x) > (1 - margin) * s.scale || std::abs(p.y) > (1 - margin) * s.scale) continue;
      TriangleHit h = locate(mesh, p);
      glm::dvec3 n(0.0);
      for (int k = 0; k < 3; ++k) n += h.bary[k] * glm::dvec3(mesh.normals[h.tri[k]]);
      n = glm::normalize(n);
      if (s.reversed_winding) n = -n;  // the back face is shaded with the flipped normal
      reference::SurfacePoint sp;
      sp.position = p;
      sp.normal = n;
      out.push_back({x, y, reference::shade(material, scene.lights, scene.ambient, sp, homogeneous_eye(camera), specular), n,
                     s.camera_distance * s.scale});
    }
  return out;
}

}  // namespace vkphong::test
