// A glTF mesh's primitives to Scene primitives, in world space (or, with
// EXT_mesh_gpu_instancing, in the mesh's space with one transform per
// instance): positions, normals (generated or repaired), colours, the texture
// coordinates the material reads, indices (strips and fans as triangle lists,
// winding kept under mirroring transforms; loops and strips of lines as line
// lists; points). Geometry is charged against
// LoadOptions::max_geometry_bytes before it is read.
#pragma once

#include <map>
#include <set>
#include <string>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/gltf_deform.h"
#include "scene/gltf_loader.h"
#include "scene/scene.h"

namespace vkphong {

class MeshReader {
 public:
  MeshReader(const tinygltf::Model& model, Scene& scene, const LoadOptions& options, std::set<std::string>& unsupported)
      : model_(model), scene_(scene), options_(options), unsupported_(unsupported) {}
  // meshes[mesh_index] placed by `world`; `node_where` ("nodes[3]") names a
  // dangling index. With `instances` (EXT_mesh_gpu_instancing's TRS matrices)
  // each instance is placed by world x instance. Morphed and skinned by
  // `deform` first (a skinned mesh is placed by its joints, not by `world`).
  void add_mesh(int mesh_index, const glm::dmat4& world, const std::string& node_where,
                const std::vector<glm::dmat4>* instances = nullptr, const MeshDeform& deform = {});

 private:
  // Where a primitive's vertices go: `bake` is applied as they are read;
  // `instances`, when not empty, then place them (Primitive::instances).
  struct Placement {
    glm::dmat4 bake;
    bool mirrored;  // det < 0 (of bake, or of every instance): the winding is reversed back
    std::vector<glm::dmat4> instances;
    MeshDeform deform;
  };
  void add_placed_mesh(int mesh_index, const Placement& place, const std::string& node_where);
  // One primitive `at` ("meshes[2].primitives[0]"), in the steps below.
  void add_primitive(const tinygltf::Primitive& src, const Placement& place, const std::string& at);
  void charge_primitive(const tinygltf::Primitive& src, int position_accessor, const std::string& at);
  void read_colors(const tinygltf::Primitive& src, size_t count, const std::string& at, Primitive& p) const;
  void read_texcoords(const tinygltf::Primitive& src, const Material* material, size_t count, const std::string& at,
                      Primitive& p);
  std::vector<uint32_t> read_indices(const tinygltf::Primitive& src, size_t count) const;
  void finish_normals(Primitive& p, const Material* material, const std::string& at);
  void light_or_unlight(Primitive& p, const std::string& at);
  uint32_t unlit_material_index(uint32_t material);
  VertexArrays read_vertices(const tinygltf::Primitive& src, const std::string& at, bool tangents) const;
  void place_vertices(const VertexArrays& v, const glm::dmat4& placement, bool mirrored, int position_accessor,
                      Primitive& p);
  void charge(size_t count, size_t bytes_per_element, const std::string& where);
  size_t accessor_count(int index) const;
  uint32_t default_material_index();
  void note_unsupported(const std::string& what) { unsupported_.insert(what); }

  const tinygltf::Model& model_;
  Scene& scene_;
  const LoadOptions& options_;
  std::set<std::string>& unsupported_;
  size_t used_ = 0;
  int default_material_ = -1;
  std::map<uint32_t, uint32_t> unlit_materials_;  // material -> its unlit_points_and_lines() twin
};

}  // namespace vkphong
