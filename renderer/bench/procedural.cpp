#include "bench/procedural.h"
#include "util/parse.h"

#include "util/error.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include "util/math_constants.h"

namespace vkphong::bench {
namespace {


// A (rows+1) x cols grid of vertices on a parametric surface; rows of quads
// become two triangles, degenerate pole rows of the sphere one.
void add_uv_sphere(Primitive& p, int stacks, int slices) {
  // Poles are single vertices; rings 1..stacks-1 have `slices` vertices each.
  auto ring_vertex = [&](int ring, int slice) { return uint32_t(1 + (ring - 1) * slices + (slice % slices)); };
  p.positions.push_back({0, float(kSphereRadius), 0});
  p.normals.push_back({0, 1, 0});
  for (int r = 1; r < stacks; ++r) {
    const double theta = kPi * r / stacks;
    for (int s = 0; s < slices; ++s) {
      const double phi = 2 * kPi * s / slices;
      glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      p.positions.push_back(glm::vec3(n * kSphereRadius));
      p.normals.push_back(glm::vec3(n));
    }
  }
  const uint32_t south = uint32_t(p.positions.size());
  p.positions.push_back({0, -float(kSphereRadius), 0});
  p.normals.push_back({0, -1, 0});
  for (int s = 0; s < slices; ++s) {  // counter-clockwise seen from outside
    p.indices.insert(p.indices.end(), {0u, ring_vertex(1, s), ring_vertex(1, s + 1)});
    p.indices.insert(p.indices.end(), {south, ring_vertex(stacks - 1, s + 1), ring_vertex(stacks - 1, s)});
  }
  for (int r = 1; r + 1 < stacks; ++r)
    for (int s = 0; s < slices; ++s) {
      uint32_t a = ring_vertex(r, s), b = ring_vertex(r, s + 1), c = ring_vertex(r + 1, s), d = ring_vertex(r + 1, s + 1);
      p.indices.insert(p.indices.end(), {a, c, d});
      p.indices.insert(p.indices.end(), {a, d, b});
    }
}

void add_torus(Primitive& p, int major_steps, int minor_steps, double R, double r) {
  // Axis of the torus: tilted 60 degrees from the view axis so the hole shows.
  const double tilt = kPi / 3;
  auto rotate = [&](glm::dvec3 v) {
    return glm::dvec3(v.x, v.y * std::cos(tilt) - v.z * std::sin(tilt), v.y * std::sin(tilt) + v.z * std::cos(tilt));
  };
  for (int i = 0; i < major_steps; ++i) {
    const double u = 2 * kPi * i / major_steps;
    for (int j = 0; j < minor_steps; ++j) {
      const double v = 2 * kPi * j / minor_steps;
      glm::dvec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      glm::dvec3 c(R * std::cos(u), R * std::sin(u), 0.0);
      p.positions.push_back(glm::vec3(rotate(c + r * n)));
      p.normals.push_back(glm::vec3(rotate(n)));
    }
  }
  auto idx = [&](int i, int j) { return uint32_t((i % major_steps) * minor_steps + (j % minor_steps)); };
  for (int i = 0; i < major_steps; ++i)
    for (int j = 0; j < minor_steps; ++j) {
      uint32_t a = idx(i, j), b = idx(i + 1, j), c = idx(i, j + 1), d = idx(i + 1, j + 1);
      p.indices.insert(p.indices.end(), {a, b, d});
      p.indices.insert(p.indices.end(), {a, d, c});
    }
}

}  // namespace

bool parse_procedural(const std::string& text, ProceduralSpec& spec) {
  std::string name = text, count;
  if (auto colon = text.find(':'); colon != std::string::npos) {
    name = text.substr(0, colon);
    count = text.substr(colon + 1);
  }
  if (name != "sphere" && name != "torus") return false;
  spec.shape = name == "sphere" ? Shape::Sphere : Shape::Torus;
  if (!count.empty()) {
    const std::optional<double> t = parse_real(count);
    if (!t || !(*t >= 1 && *t <= 1e8)) {
      // "sphere:0" names a procedural scene with a count out of range, unless a file has that name.
      std::error_code ec;
      if (std::filesystem::exists(text, ec)) return false;
      fail(ErrorKind::Usage, text + ": a procedural scene (" + name + "[:T]) takes T from 1 to 100000000 triangles");
    }
    spec.triangles = size_t(*t);
  }
  return true;
}

std::string describe(const ProceduralSpec& spec) {
  return std::string(spec.shape == Shape::Sphere ? "sphere" : "torus") + ":" + std::to_string(spec.triangles);
}

namespace {

// The procedural scene's lights: a k x k grid of a rect light's samples
// (spec.samples), or spec.lights point lights on a ring. Total light intensity
// is the same for every count, so images stay comparable.
void add_bench_lights(Scene& scene, const ProceduralSpec& spec) {
  if (spec.samples > 0) {
    const int k = std::max(1, int(std::lround(std::sqrt(double(spec.samples)))));
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        Light l;
        l.name = "rect[" + std::to_string(i) + "," + std::to_string(j) + "]";
        l.position = glm::dvec3(1.5 + 2.0 * ((i + 0.5) / k - 0.5), 2.0 + 2.0 * ((j + 0.5) / k - 0.5), 3.0);
        l.intensity = glm::dvec3(16.0 / (k * k));
        scene.lights.push_back(l);
      }
  } else {
    const int n = std::max(0, spec.lights);
    for (int i = 0; i < n; ++i) {
      Light l;
      l.name = "ring[" + std::to_string(i) + "]";
      const double a = 2 * kPi * (i + 0.25) / std::max(n, 1);
      l.position = glm::dvec3(2.5 * std::cos(a), 2.5 * std::sin(a), 3.0);
      l.intensity = glm::dvec3(16.0 / n);
      scene.lights.push_back(l);
    }
  }
}

}  // namespace

Scene make_procedural_scene(const ProceduralSpec& spec) {
  Scene scene;
  scene.source = describe(spec);
  Primitive p;
  p.name = scene.source;
  const double t = double(std::max<size_t>(spec.triangles, 20));
  if (spec.shape == Shape::Sphere) {
    // T = 2 * slices * (stacks - 1) with slices = 2 * stacks.
    int stacks = std::max(2, int(std::lround(0.5 + std::sqrt(0.25 + t / 4.0))));
    int slices = std::max(3, int(std::lround(t / (2.0 * (stacks - 1)))));
    add_uv_sphere(p, stacks, slices);
  } else {
    // T = 2 * major * minor with major = 2.5 * minor (R / r).
    int minor = std::max(3, int(std::lround(std::sqrt(t / 5.0))));
    int major = std::max(3, int(std::lround(t / (2.0 * minor))));
    add_torus(p, major, minor, 1.0, 0.4);
  }
  scene.primitives.push_back(std::move(p));

  Material m;
  m.name = "bench";
  m.ambient = glm::dvec3(0.2, 0.2, 0.25);
  m.diffuse = glm::dvec3(0.7, 0.5, 0.3);
  m.specular = glm::dvec3(0.5);
  m.shininess = 40.0;
  m.specular_model = SpecularModel::Phong;
  scene.materials.push_back(m);
  scene.ambient = glm::dvec3(0.1);

  add_bench_lights(scene, spec);

  Camera c;
  c.name = "bench";
  c.camera_to_world = glm::dmat4(1.0);
  c.camera_to_world[3] = glm::dvec4(0, 0, 4.0, 1.0);
  c.yfov = 0.7;  // the sphere fills about two thirds of the height
  c.znear = 0.1;
  scene.cameras.push_back(c);
  scene.bounds_min = glm::dvec3(-1.4);
  scene.bounds_max = glm::dvec3(1.4);
  return scene;
}

}  // namespace vkphong::bench
