#include "scene/scene.h"

#include <cmath>

#include "scene/gltf_materials.h"
#include "scene/pbr_mapping.h"

namespace vkphong {

const char* to_string(ShadingModel m) { return shading_model_info(m).name; }

const char* to_string(SpecularModel m) {
  switch (m) {
    case SpecularModel::None: return "none";
    case SpecularModel::Phong: return "phong";
    case SpecularModel::Blinn: return "blinn";
  }
  return "?";
}

const char* to_string(AlphaMode m) {
  switch (m) {
    case AlphaMode::Opaque: return "OPAQUE";
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
  }
  return "?";
}

const char* to_string(Topology t) {
  switch (t) {
    case Topology::Triangles: return "triangles";
    case Topology::Lines: return "lines";
    case Topology::Points: return "points";
  }
  return "?";
}

std::optional<ShadingModel> parse_shading_model(const std::string& s) {
  for (ShadingModel m : kAllShadingModels)
    if (s == to_string(m)) return m;
  return std::nullopt;
}

const char* shading_model_names() {
  static const std::string names = [] {
    std::string s;
    for (const ShadingModelInfo& m : kShadingModels) s += (s.empty() ? "" : ", ") + std::string(m.name);
    return s;
  }();
  return names.c_str();
}

std::optional<SpecularModel> parse_specular_model(const std::string& s) {
  if (s == "phong") return SpecularModel::Phong;
  if (s == "blinn") return SpecularModel::Blinn;
  return std::nullopt;
}

const char* to_string(Precision p) {
  switch (p) {
    case Precision::Fp16: return "fp16";
    case Precision::Fp32: return "fp32";
    case Precision::Fp64: return "fp64";
  }
  return "?";
}

std::optional<Precision> parse_precision(const std::string& s) {
  for (Precision p : {Precision::Fp16, Precision::Fp32, Precision::Fp64})
    if (s == to_string(p)) return p;
  return std::nullopt;
}

Material default_material() {
  // glTF 2.0's default: baseColor 1, metallic 1, roughness 1, mapped as every pbr material.
  Material m;
  m.name = "glTF default material";
  set_phong_parameters(phong_from_metallic_roughness(glm::dvec3(1.0), 1.0, 1.0), m);
  m.specular_model = SpecularModel::Blinn;
  m.texel_model = TexelModel::MetallicRoughness;
  m.pbr_colour = glm::dvec3(1.0);
  m.metallic = 1.0;
  m.roughness = 1.0;
  return m;
}

std::vector<glm::dvec3> instance_box_corners(const Primitive& p, size_t i) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& v : p.positions) {
    lo = glm::min(lo, glm::dvec3(v));
    hi = glm::max(hi, glm::dvec3(v));
  }
  std::vector<glm::dvec3> corners;
  if (p.positions.empty()) return corners;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 local(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
    corners.push_back(glm::dvec3(p.instance(i) * glm::dvec4(local, 1.0)));
  }
  return corners;
}

size_t Scene::vertex_count() const {
  size_t n = 0;
  for (const auto& p : primitives) n += p.positions.size();
  return n;
}

size_t Scene::triangle_count() const { return count_of(Topology::Triangles); }

size_t Scene::count_of(Topology t) const {
  size_t n = 0;
  for (const auto& p : primitives)
    if (p.topology == t) n += p.element_count() * p.instance_count();
  return n;
}

size_t Scene::instanced_primitive_count() const {
  size_t n = 0;
  for (const auto& p : primitives) n += p.instances.empty() ? 0 : 1;
  return n;
}

size_t Scene::instance_count() const {
  size_t n = 0;
  for (const auto& p : primitives) n += p.instances.size();
  return n;
}

}  // namespace vkphong
