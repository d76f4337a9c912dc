#include "scene/gltf_meshes.h"

#include <algorithm>
#include <cmath>

#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_skin_binding.h"
#include "scene/normals.h"
#include "util/error.h"

namespace vkphong {
namespace {

std::vector<uint32_t> triangle_list(int mode, std::vector<uint32_t> idx, const std::string& where) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    idx.resize(idx.size() - idx.size() % 3);
    return idx;
  }
  if (idx.size() < 3) return out;
  for (size_t i = 2; i < idx.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Alternate winding so every triangle keeps the strip's orientation.
      if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
      else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
    } else {
      fail(ErrorKind::Input, where + ": unexpected mode");
    }
  }
  return out;
}

// LINES as they are (an odd last index dropped), LINE_STRIP's consecutive
// pairs, LINE_LOOP's too and the closing pair (last, first); POINTS as they are.
std::vector<uint32_t> line_or_point_list(int mode, std::vector<uint32_t> idx) {
  if (mode == TINYGLTF_MODE_POINTS) return idx;
  if (mode == TINYGLTF_MODE_LINE) {
    idx.resize(idx.size() - idx.size() % 2);
    return idx;
  }
  std::vector<uint32_t> out;
  if (idx.size() < 2) return out;
  for (size_t i = 1; i < idx.size(); ++i) out.insert(out.end(), {idx[i - 1], idx[i]});
  if (mode == TINYGLTF_MODE_LINE_LOOP && idx.size() > 2) out.insert(out.end(), {idx.back(), idx.front()});
  return out;
}

Topology topology_of(int mode) {
  if (mode == TINYGLTF_MODE_POINTS) return Topology::Points;
  if (mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP)
    return Topology::Lines;
  return Topology::Triangles;
}

// The colour of points and lines without (usable) normals: the material's base
// colour (x COLOR_0, x the base colour texture) as emission, no lights, no
// ambient: what an unlit viewer shows. The base colour is the pbr factor
// (baseColorFactor, diffuseFactor), else KHR_materials_common's diffuse (or a
// CONSTANT material's emission); its texture becomes the emissive map.
Material unlit_points_and_lines(const Material& m) {
  Material u = m;
  u.name = m.name + " (unlit points and lines)";
  glm::dvec3 colour = m.pbr_colour;
  if (m.texel_model == TexelModel::Factors)
    colour = !m.lit ? m.emission : glm::any(glm::greaterThan(m.diffuse, glm::dvec3(0.0))) ? m.diffuse : m.pbr_colour;
  u.emission = colour;
  u.ambient = u.diffuse = u.specular = u.transmission = glm::dvec3(0.0);
  u.specular_model = SpecularModel::None;
  u.lit = false;
  u.vertex_colored_emission = true;
  u.schlick_weight = false;
  u.texel_model = TexelModel::Factors;
  for (TextureRef& ref : u.maps) ref = TextureRef{};
  u.map(MapSlot::Emissive) = m.map(MapSlot::Base);
  return u;
}

}  // namespace

// Geometry the Scene will hold, charged before it is read.
void MeshReader::charge(size_t count, size_t bytes_per_element, const std::string& where) {
  const size_t limit = options_.max_geometry_bytes;
  if (bytes_per_element && count > (limit - std::min(limit, used_)) / bytes_per_element)
    fail(ErrorKind::Input, where + ": the scene needs more than " + std::to_string(limit >> 20) +
                               " MiB of geometry, vkphong's limit (docs/robustness.md)");
  used_ += count * bytes_per_element;
}

size_t MeshReader::accessor_count(int index) const {
  return index >= 0 && size_t(index) < model_.accessors.size() ? model_.accessors[size_t(index)].count : 0;
}

// The primitive's object-space positions, normals (when the file has them) and
// TANGENT (when asked and present), counts checked against POSITION's.
VertexArrays MeshReader::read_vertices(const tinygltf::Primitive& src, const std::string& at, bool tangents) const {
  VertexArrays v;
  const int pos = src.attributes.at("POSITION");
  const std::vector<float> positions = read_float_accessor(model_, pos, 3);
  const size_t count = positions.size() / 3;
  v.positions.resize(count);
  for (size_t i = 0; i < count; ++i) v.positions[i] = glm::dvec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
  auto nrm = src.attributes.find("NORMAL");
  if (nrm != src.attributes.end()) {
    const std::vector<float> normals = read_float_accessor(model_, nrm->second, 3);
    if (normals.size() != positions.size()) fail(ErrorKind::Input, at + ": NORMAL and POSITION counts differ");
    v.normals.resize(count);
    for (size_t i = 0; i < count; ++i) v.normals[i] = glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
  }
  auto tan = src.attributes.find("TANGENT");
  if (tangents && tan != src.attributes.end()) {
    const std::vector<float> t = read_float_accessor(model_, tan->second, 4);
    if (t.size() / 4 != count) fail(ErrorKind::Input, at + ": TANGENT and POSITION counts differ");
    v.tangents.resize(count);
    for (size_t i = 0; i < count; ++i) v.tangents[i] = glm::dvec4(t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3]);
  }
  return v;
}

// Into p, in world space by `placement`: positions (an error names the
// accessor of one that is not finite), normals by the inverse transpose, and
// TANGENT's xyz as a surface direction (as positions) with w the handedness,
// flipped with the winding by a mirroring transform.
void MeshReader::place_vertices(const VertexArrays& v, const glm::dmat4& placement, bool mirrored, int position_accessor,
                                Primitive& p) {
  const size_t count = v.positions.size();
  p.positions.resize(count);
  for (size_t i = 0; i < count; ++i) {
    p.positions[i] = glm::vec3(placement * glm::dvec4(v.positions[i], 1.0));
    if (!std::isfinite(p.positions[i].x) || !std::isfinite(p.positions[i].y) || !std::isfinite(p.positions[i].z))
      fail(ErrorKind::Input, "accessors[" + std::to_string(position_accessor) + "]: position " + std::to_string(i) +
                                 " is not finite");
  }
  const glm::dmat3 linear(placement);
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
  p.normals.resize(v.normals.size());
  for (size_t i = 0; i < v.normals.size(); ++i) p.normals[i] = glm::vec3(normal_matrix * v.normals[i]);
  p.tangents.resize(v.tangents.size());
  for (size_t i = 0; i < v.tangents.size(); ++i) {
    const glm::vec3 d = glm::vec3(linear * glm::dvec3(v.tangents[i]));
    const float w = (v.tangents[i].w < 0.0 ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f);
    p.tangents[i] = glm::vec4(std::isfinite(d.x + d.y + d.z) ? d : glm::vec3(0.0f), w);
  }
}

void MeshReader::add_mesh(int mesh_index, const glm::dmat4& world, const std::string& node_where,
                          const std::vector<glm::dmat4>* instances, const MeshDeform& deform) {
  if (!instances) {
    add_placed_mesh(mesh_index, Placement{world, glm::determinant(glm::dmat3(world)) < 0.0, {}, deform}, node_where);
    return;
  }
  // EXT_mesh_gpu_instancing: world x instance TRS per instance, the vertices
  // read in the mesh's own space. Mirroring instances are drawn apart (their
  // winding restored), so that one draw has one handedness.
  charge(instances->size(), sizeof(glm::dmat4), node_where + ".extensions.EXT_mesh_gpu_instancing");
  for (bool mirrored : {false, true}) {
    Placement place{glm::dmat4(1.0), mirrored, {}, deform};
    for (const glm::dmat4& instance : *instances) {
      const glm::dmat4 m = world * instance;
      if ((glm::determinant(glm::dmat3(m)) < 0.0) == mirrored) place.instances.push_back(m);
    }
    if (!place.instances.empty()) add_placed_mesh(mesh_index, place, node_where);
  }
}

void MeshReader::add_placed_mesh(int mesh_index, const Placement& place, const std::string& node_where) {
  const std::string where = "meshes[" + std::to_string(mesh_index) + "]";
  if (size_t(mesh_index) >= model_.meshes.size()) fail(ErrorKind::Input, node_where + ".mesh: " + where + " does not exist");
  const tinygltf::Mesh& mesh = model_.meshes[size_t(mesh_index)];
  for (size_t pi = 0; pi < mesh.primitives.size(); ++pi)
    add_primitive(mesh.primitives[pi], place, where + ".primitives[" + std::to_string(pi) + "]");
}

void MeshReader::charge_primitive(const tinygltf::Primitive& src, int position_accessor, const std::string& at) {
  // Positions and normals (12 bytes each), colours (16), and the temporaries while reading.
  const size_t vertices = accessor_count(position_accessor);
  charge(vertices, src.attributes.count("COLOR_0") ? 56 : 40, "accessors[" + std::to_string(position_accessor) + "]");
  // Indices: a strip or fan of n becomes up to 3n, plus the index array read.
  const size_t index_count = src.indices >= 0 ? accessor_count(src.indices) : vertices;
  charge(index_count, 16, src.indices >= 0 ? "accessors[" + std::to_string(src.indices) + "]" : at);
  // Texture coordinate sets (8 bytes each) and tangents (16) for the material's maps.
  if (src.material >= 0 && size_t(src.material) < scene_.materials.size()) {
    const Material& mm = scene_.materials[size_t(src.material)];
    size_t extra = mm.has_map(MapSlot::Normal) ? 16 : 0;
    for (int set = 0; set < 2; ++set)
      for (const TextureRef& ref : mm.maps)
        if (ref.present() && ref.texcoord == set) { extra += 8; break; }
    charge(vertices, extra, at);
  }
}

void MeshReader::add_primitive(const tinygltf::Primitive& src, const Placement& place, const std::string& at) {
  const MeshDeform& deform = place.deform;
  // Skinned: the joint matrices place the vertices; the node's transform is not applied.
  const bool skinned = deform.joints && !deform.joints->empty();
  const glm::dmat4 world = skinned ? glm::dmat4(1.0) : place.bake;
  const bool mirrored = skinned ? glm::determinant(glm::dmat3(deform.joints->front())) < 0.0 : place.mirrored;
  const int mode = src.mode == -1 ? TINYGLTF_MODE_TRIANGLES : src.mode;
  if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN)
    fail(ErrorKind::Input, at + ".mode: " + std::to_string(src.mode) + " is not a glTF primitive mode (0-6)");
  auto pos = src.attributes.find("POSITION");
  if (pos == src.attributes.end()) fail(ErrorKind::Input, at + ": has no POSITION attribute");
  charge_primitive(src, pos->second, at);

  Primitive p;
  p.name = at;
  const Material* material = src.material >= 0 && size_t(src.material) < scene_.materials.size()
                                 ? &scene_.materials[size_t(src.material)] : nullptr;
  VertexArrays v = read_vertices(src, at, material && material->has_map(MapSlot::Normal));
  const size_t count = v.positions.size();
  if (deform.weights && !src.targets.empty()) apply_morph_targets(model_, src, *deform.weights, v, at);
  VertexArrays bind;  // skinned: the GPU skins these (Primitive::skin)
  if (skinned) bind = v;
  if (skinned)
    if (size_t bad = apply_skin(model_, src, *deform.joints, v, at))
      scene_.warnings.push_back(at + ": " + std::to_string(bad) + " vertex(es) with no usable skin weights drawn unskinned");
  place_vertices(v, world, mirrored, pos->second, p);
  read_colors(src, count, at, p);
  read_texcoords(src, material, count, at, p);
  p.topology = topology_of(mode);
  p.instances = place.instances;
  std::vector<uint32_t> indices = read_indices(src, count);
  if (p.topology != Topology::Triangles) {
    p.indices = line_or_point_list(mode, std::move(indices));
  } else {
    p.indices = triangle_list(mode, std::move(indices), at);
  }
  // A mirroring transform turns counter-clockwise faces clockwise: restore the winding.
  if (mirrored && p.topology == Topology::Triangles)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) std::swap(p.indices[t + 1], p.indices[t + 2]);
  finish_normals(p, material, at);

  if (src.material >= 0) {
    if (size_t(src.material) >= model_.materials.size()) fail(ErrorKind::Input, at + ".material: does not exist");
    p.material = uint32_t(src.material);
  } else {
    p.material = default_material_index();
  }
  if (p.topology != Topology::Triangles && p.normals.empty()) {
    p.normals.assign(p.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));  // read by no lighting
    p.material = unlit_material_index(p.material);
  }
  if (skinned)
    p.skin = skin_binding(model_, src, bind, deform, mirrored,
                          material && material->has_map(MapSlot::Normal) ? material->map(MapSlot::Normal).texcoord : 0, p, at,
                          scene_.warnings);
  if (!p.indices.empty()) scene_.primitives.push_back(std::move(p));
}

void MeshReader::read_colors(const tinygltf::Primitive& src, size_t count, const std::string& at, Primitive& p) const {
  auto col = src.attributes.find("COLOR_0");
  if (col == src.attributes.end()) return;
  const int comps = col->second >= 0 && size_t(col->second) < model_.accessors.size() &&
                            model_.accessors[size_t(col->second)].type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
  std::vector<float> colors = read_float_accessor(model_, col->second, comps);
  if (colors.size() / size_t(comps) != count) fail(ErrorKind::Input, at + ": COLOR_0 and POSITION counts differ");
  p.colors.resize(count);
  for (size_t i = 0; i < count; ++i)
    p.colors[i] = glm::vec4(colors[comps * i], colors[comps * i + 1], colors[comps * i + 2],
                            comps == 4 ? colors[comps * i + 3] : 1.0f);
}

// The texture coordinate sets the material's maps read (TEXCOORD_0, _1).
void MeshReader::read_texcoords(const tinygltf::Primitive& src, const Material* material, size_t count,
                                const std::string& at, Primitive& p) {
  for (int set = 0; set < 2 && material; ++set) {
    bool used = false;
    for (const TextureRef& ref : material->maps) used |= ref.present() && ref.texcoord == set;
    if (!used) continue;
    const std::string name = "TEXCOORD_" + std::to_string(set);
    auto uv = src.attributes.find(name);
    if (uv != src.attributes.end()) {
      std::vector<float> uvs = read_float_accessor(model_, uv->second, 2);
      if (uvs.size() / 2 != count) fail(ErrorKind::Input, at + ": " + name + " and POSITION counts differ");
      p.texcoords[set].resize(count);
      for (size_t i = 0; i < count; ++i) p.texcoords[set][i] = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
    } else {
      scene_.warnings.push_back(at + ": the material's texture needs " + name + ", which is missing; using (0, 0)");
    }
  }
}

// The index accessor's indices, each checked against the vertex count; none: 0..count-1.
std::vector<uint32_t> MeshReader::read_indices(const tinygltf::Primitive& src, size_t count) const {
  std::vector<uint32_t> indices;
  if (src.indices >= 0) {
    indices = read_index_accessor(model_, src.indices);
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= count)
        fail(ErrorKind::Input, "accessors[" + std::to_string(src.indices) + "]: index " + std::to_string(i) + " = " +
                                   std::to_string(indices[i]) + " is past the vertex count " + std::to_string(count));
  } else {
    indices.resize(count);
    for (size_t i = 0; i < count; ++i) indices[i] = uint32_t(i);
  }
  return indices;
}

// Normals generated, repaired or judged (points and lines), then tangents for a normal map.
void MeshReader::finish_normals(Primitive& p, const Material* material, const std::string& at) {
  if (p.topology != Topology::Triangles) {
    light_or_unlight(p, at);
  } else if (p.normals.empty()) {
    generate_vertex_normals(p);
  } else if (size_t bad = repair_vertex_normals(p)) {
    scene_.warnings.push_back(at + ": " + std::to_string(bad) + " unusable normal(s) replaced by face normals");
  }
  // No TANGENT: generated per vertex from the normal map's coordinates.
  if (material && material->has_map(MapSlot::Normal) && p.tangents.empty())
    generate_vertex_tangents(p, material->map(MapSlot::Normal).texcoord);
}

// Points and lines are lit with their normals when every one is usable;
// otherwise (none in the file, or one zero or non-finite) they get the
// material's unlit colour (add_primitive gives them that material).
void MeshReader::light_or_unlight(Primitive& p, const std::string& at) {
  for (const glm::vec3& n : p.normals) {
    const float len = glm::length(n);
    if (!(len > 1e-20f) || !std::isfinite(len)) {
      scene_.warnings.push_back(at + ": a point or line normal is unusable; the primitive is drawn unlit");
      p.normals.clear();
      return;
    }
  }
  for (glm::vec3& n : p.normals) n = glm::normalize(n);
}

uint32_t MeshReader::unlit_material_index(uint32_t material) {
  auto it = unlit_materials_.find(material);
  if (it != unlit_materials_.end()) return it->second;
  const uint32_t index = uint32_t(scene_.materials.size());
  scene_.materials.push_back(unlit_points_and_lines(scene_.materials[material]));
  unlit_materials_[material] = index;
  return index;
}

uint32_t MeshReader::default_material_index() {
  if (default_material_ < 0) {
    default_material_ = int(scene_.materials.size());
    scene_.materials.push_back(default_material());
  }
  return uint32_t(default_material_);
}

}  // namespace vkphong
