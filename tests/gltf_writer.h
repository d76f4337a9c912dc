// Builds small glTF files for tests: one triangle mesh with positions and
// normals (data: URI buffer), KHR_materials_common or pbr materials,
// KHR_lights_punctual lights, cameras. Writes JSON that the real loader reads,
// so render tests cross the same path a user's file does.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace vkphong::test {

struct TestMesh {
  std::vector<glm::vec3> positions, normals;  // normals may be empty
  std::vector<uint32_t> indices;
};

// A square [-h, h]^2 in the plane z = z0 facing +Z, as an n x n grid of quads.
TestMesh grid_plane(float half_size, int n, float z0 = 0.0f);

// A KHR_materials_common material object.
nlohmann::json common_material(const std::string& technique, glm::vec3 ambient, glm::vec3 diffuse, glm::vec3 specular,
                               double shininess, const nlohmann::json& extras = nullptr);

// Writes `doc` (nlohmann's dump(indent)) to `path` and returns the path.
std::string write_json(const nlohmann::json& doc, const std::string& path, int indent = -1);

class GltfWriter {
 public:
  GltfWriter();
  // Adds the mesh as meshes[k] with one primitive using `material`; returns k.
  int add_mesh(const TestMesh& mesh, int material);
  int add_material(const nlohmann::json& material);
  // A float accessor of `components` (3: VEC3, 4: VEC4) per element, e.g. an
  // EXT_mesh_gpu_instancing attribute or COLOR_0; returns its index.
  int add_float_accessor(const std::vector<float>& values, int components);
  // A KHR_materials_common material.
  int add_common_material(const std::string& technique, glm::vec3 ambient, glm::vec3 diffuse, glm::vec3 specular,
                          double shininess, const nlohmann::json& extras = nullptr);
  int add_light(const nlohmann::json& light);
  // Nodes at the root of scene 0.
  int add_node(const nlohmann::json& node);
  void set_scene_extras(const nlohmann::json& extras);
  nlohmann::json& json() { return doc_; }
  // Writes the file (buffer embedded as a data: URI) and returns its path.
  std::string write(const std::string& path);

 private:
  nlohmann::json doc_;
  std::vector<unsigned char> bin_;
  int add_view_and_accessor(const void* data, size_t bytes, int component_type, const char* type, size_t count,
                            int target, const nlohmann::json& min = nullptr, const nlohmann::json& max = nullptr);
};

// A fresh empty directory under the test temp dir.
std::string make_temp_dir(const std::string& tag);  // removed at exit (VKPHONG_KEEP_TEST_FILES=1 keeps it)

}  // namespace vkphong::test
