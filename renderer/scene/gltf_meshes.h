// A glTF mesh's primitives to Scene primitives, in world space: positions,
// normals (generated or repaired), colours, the texture coordinates the
// material reads, indices (strips and fans as triangle lists, winding kept
// under mirroring transforms). Geometry is charged against
// LoadOptions::max_geometry_bytes before it is read.
#pragma once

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
  // meshes[mesh_index] placed by `world` (a skinned instance: by its joints),
  // morphed and skinned by `deform`; `node_where` ("nodes[3]") names a dangling index.
  void add_mesh(int mesh_index, const glm::dmat4& world, const std::string& node_where, const MeshDeform& deform = {});

 private:
  VertexArrays read_vertices(const tinygltf::Primitive& src, const std::string& at, bool tangents) const;
  void place_vertices(const VertexArrays& v, const glm::dmat4& placement, int position_accessor, Primitive& p);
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
};

}  // namespace vkphong
