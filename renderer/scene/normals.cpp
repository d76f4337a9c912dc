#include "scene/normals.h"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace vkphong {
namespace {

bool usable(const glm::vec3& n) {
  const float len = glm::length(n);
  return std::isfinite(len) && len > 1e-20f;
}

// Sum of unit face normals per vertex, pooled over vertices that share a position.
std::vector<glm::dvec3> pooled_face_normal_sums(const Primitive& p) {
  std::map<std::tuple<float, float, float>, size_t> slot_of;
  std::vector<size_t> slot(p.positions.size());
  for (size_t i = 0; i < p.positions.size(); ++i) {
    const glm::vec3& v = p.positions[i];
    slot[i] = slot_of.emplace(std::make_tuple(v.x, v.y, v.z), slot_of.size()).first->second;
  }
  std::vector<glm::dvec3> sums(slot_of.size(), glm::dvec3(0.0));
  for (size_t t = 0; t < p.triangle_count(); ++t) {
    const uint32_t* tri = &p.indices[3 * t];
    glm::dvec3 a(p.positions[tri[0]]), b(p.positions[tri[1]]), c(p.positions[tri[2]]);
    glm::dvec3 n = glm::cross(b - a, c - a);
    double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    for (int k = 0; k < 3; ++k) sums[slot[tri[k]]] += n / len;
  }
  std::vector<glm::dvec3> per_vertex(p.positions.size());
  for (size_t i = 0; i < p.positions.size(); ++i) per_vertex[i] = sums[slot[i]];
  return per_vertex;
}

glm::vec3 normalised_or_z(const glm::dvec3& s) {
  double len = glm::length(s);
  return (len > 0.0 && std::isfinite(len)) ? glm::vec3(s / len) : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

glm::vec3 triangle_normal(const Primitive& p, size_t t) {
  const uint32_t* tri = &p.indices[3 * t];
  glm::dvec3 a(p.positions[tri[0]]), b(p.positions[tri[1]]), c(p.positions[tri[2]]);
  glm::dvec3 n = glm::cross(b - a, c - a);
  double len = glm::length(n);
  if (len > 0.0 && std::isfinite(len)) return glm::vec3(n / len);
  glm::dvec3 mean(0.0);
  if (!p.normals.empty())
    for (int k = 0; k < 3; ++k) mean += glm::dvec3(p.normals[tri[k]]);
  return normalised_or_z(mean);
}

void generate_vertex_normals(Primitive& p) {
  std::vector<glm::dvec3> sums = pooled_face_normal_sums(p);
  p.normals.resize(p.positions.size());
  for (size_t i = 0; i < p.positions.size(); ++i) p.normals[i] = normalised_or_z(sums[i]);
  p.generated_normals = true;
}

// The closest point of a triangle to a point, by the Voronoi region it falls
// in (Ericson, Real-Time Collision Detection, 5.1.5), here to the origin.
double distance_to_origin(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return glm::length(a);
  const glm::dvec3 bp = -b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return glm::length(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return glm::length(a + d1 / (d1 - d3) * ab);
  const glm::dvec3 cp = -c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return glm::length(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return glm::length(a + d2 / (d2 - d6) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return glm::length(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double denom = 1.0 / (va + vb + vc);  // inside: by its barycentric coordinates
  return glm::length(a + ab * (vb * denom) + ac * (vc * denom));
}

bool can_interpolate_to_zero(const Primitive& p) {
  if (p.indices.empty()) return false;
  if (p.normals.empty()) return true;
  for (const glm::vec3& n : p.normals)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return true;
  // A line interpolates along its segment, a point not at all: a triangle with
  // a repeated corner is either.
  const size_t step = indices_per_primitive(p.topology);
  for (size_t t = 0; t + step - 1 < p.indices.size(); t += step) {
    const uint32_t* e = &p.indices[t];
    const double d = distance_to_origin(glm::dvec3(p.normals[e[0]]), glm::dvec3(p.normals[e[step > 1 ? 1 : 0]]),
                                        glm::dvec3(p.normals[e[step - 1]]));
    if (!(d >= kMinInterpolatedNormal)) return true;
  }
  return false;
}

size_t repair_vertex_normals(Primitive& p) {
  size_t bad = 0;
  for (const glm::vec3& n : p.normals) bad += !usable(n);
  std::vector<glm::dvec3> sums;
  if (bad) sums = pooled_face_normal_sums(p);
  for (size_t i = 0; i < p.normals.size(); ++i)
    p.normals[i] = usable(p.normals[i]) ? normalised_or_z(glm::dvec3(p.normals[i])) : normalised_or_z(sums[i]);
  return bad;
}

void generate_vertex_tangents(Primitive& p, int set) {
  const std::vector<glm::vec2>& uv = p.texcoords[set];
  std::vector<glm::dvec3> du(p.positions.size(), glm::dvec3(0.0)), dv(p.positions.size(), glm::dvec3(0.0));
  if (uv.size() == p.positions.size())
    for (size_t t = 0; t < p.triangle_count(); ++t) {
      const uint32_t* tri = &p.indices[3 * t];
      const glm::dvec3 e1 = glm::dvec3(p.positions[tri[1]]) - glm::dvec3(p.positions[tri[0]]);
      const glm::dvec3 e2 = glm::dvec3(p.positions[tri[2]]) - glm::dvec3(p.positions[tri[0]]);
      const glm::dvec2 d1 = glm::dvec2(uv[tri[1]]) - glm::dvec2(uv[tri[0]]);
      const glm::dvec2 d2 = glm::dvec2(uv[tri[2]]) - glm::dvec2(uv[tri[0]]);
      const double r = d1.x * d2.y - d2.x * d1.y;
      if (!(std::abs(r) > 1e-20) || !std::isfinite(r)) continue;  // no uv area: no frame from this triangle
      // dP/du and dP/dv across the triangle, summed unnormalised (Lengyel), so
      // larger triangles weigh more.
      const glm::dvec3 pu = (e1 * d2.y - e2 * d1.y) / r, pv = (e2 * d1.x - e1 * d2.x) / r;
      if (!std::isfinite(glm::dot(pu, pu) + glm::dot(pv, pv))) continue;
      for (int k = 0; k < 3; ++k) {
        du[tri[k]] += pu;
        dv[tri[k]] += pv;
      }
    }
  p.tangents.resize(p.positions.size());
  for (size_t i = 0; i < p.positions.size(); ++i) {
    const glm::dvec3 n(p.normals[i]);
    const glm::dvec3 t = du[i] - n * glm::dot(n, du[i]);  // Gram-Schmidt against the vertex normal
    const double len = glm::length(t);
    if (!(len > 1e-20) || !std::isfinite(len)) {
      p.tangents[i] = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);  // no frame: the shader leaves the normal as it is
      continue;
    }
    // glTF's bitangent cross(N, T) * w points up the image, i.e. along -dP/dv (v runs down).
    const double w = glm::dot(glm::cross(n, t), -dv[i]) < 0.0 ? -1.0 : 1.0;
    p.tangents[i] = glm::vec4(glm::vec3(t / len), float(w));
  }
}

}  // namespace vkphong
