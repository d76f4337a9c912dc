#include "gltf_writer.h"

#include "gltf_bytes.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <gtest/gtest.h>

namespace vkphong::test {

TestMesh grid_plane(float h, int n, float z0) {
  TestMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.push_back({-h + 2 * h * i / n, -h + 2 * h * j / n, z0});
      m.normals.push_back({0, 0, 1});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});  // counter-clockwise seen from +Z
    }
  return m;
}

GltfWriter::GltfWriter() {
  doc_ = {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", {{{"nodes", nlohmann::json::array()}}}},
          {"nodes", nlohmann::json::array()},
          {"meshes", nlohmann::json::array()},
          {"materials", nlohmann::json::array()},
          {"accessors", nlohmann::json::array()},
          {"bufferViews", nlohmann::json::array()},
          {"extensionsUsed", {"KHR_materials_common", "KHR_lights_punctual"}},
          {"extensions", {{"KHR_lights_punctual", {{"lights", nlohmann::json::array()}}}}}};
}

int GltfWriter::add_view_and_accessor(const void* data, size_t bytes, int component_type, const char* type,
                                      size_t count, int target, const nlohmann::json& min, const nlohmann::json& max) {
  while (bin_.size() % 4) bin_.push_back(0);
  size_t offset = bin_.size();
  bin_.resize(offset + bytes);
  std::memcpy(bin_.data() + offset, data, bytes);
  doc_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
  nlohmann::json acc = {{"bufferView", doc_["bufferViews"].size() - 1},
                        {"componentType", component_type},
                        {"count", count},
                        {"type", type}};
  if (!min.is_null()) acc["min"] = min;
  if (!max.is_null()) acc["max"] = max;
  doc_["accessors"].push_back(acc);
  return int(doc_["accessors"].size() - 1);
}

int GltfWriter::add_mesh(const TestMesh& mesh, int material) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (auto& p : mesh.positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  int pos = add_view_and_accessor(mesh.positions.data(), mesh.positions.size() * 12, 5126, "VEC3",
                                  mesh.positions.size(), 34962, {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
  nlohmann::json attributes = {{"POSITION", pos}};
  if (!mesh.normals.empty())
    attributes["NORMAL"] = add_view_and_accessor(mesh.normals.data(), mesh.normals.size() * 12, 5126, "VEC3",
                                                 mesh.normals.size(), 34962);
  int idx = add_view_and_accessor(mesh.indices.data(), mesh.indices.size() * 4, 5125, "SCALAR", mesh.indices.size(),
                                  34963);
  nlohmann::json prim = {{"attributes", attributes}, {"indices", idx}, {"mode", 4}};
  if (material >= 0) prim["material"] = material;
  doc_["meshes"].push_back({{"primitives", {prim}}});
  return int(doc_["meshes"].size() - 1);
}

int GltfWriter::add_float_accessor(const std::vector<float>& values, int components) {
  return add_view_and_accessor(values.data(), values.size() * 4, 5126, components == 4 ? "VEC4" : "VEC3",
                               values.size() / size_t(components), 34962);
}

int GltfWriter::add_material(const nlohmann::json& material) {
  doc_["materials"].push_back(material);
  return int(doc_["materials"].size() - 1);
}

nlohmann::json common_material(const std::string& technique, glm::vec3 a, glm::vec3 d, glm::vec3 s,
                               double shininess, const nlohmann::json& extras) {
  nlohmann::json m = {{"extensions",
                       {{"KHR_materials_common",
                         {{"technique", technique},
                          {"values",
                           {{"ambient", {a.x, a.y, a.z, 1}},
                            {"diffuse", {d.x, d.y, d.z, 1}},
                            {"specular", {s.x, s.y, s.z, 1}},
                            {"shininess", shininess}}}}}}}};
  if (!extras.is_null()) m["extras"] = extras;
  return m;
}

int GltfWriter::add_common_material(const std::string& technique, glm::vec3 a, glm::vec3 d, glm::vec3 s,
                                    double shininess, const nlohmann::json& extras) {
  return add_material(common_material(technique, a, d, s, shininess, extras));
}

int GltfWriter::add_light(const nlohmann::json& light) {
  auto& lights = doc_["extensions"]["KHR_lights_punctual"]["lights"];
  lights.push_back(light);
  return int(lights.size() - 1);
}

int GltfWriter::add_node(const nlohmann::json& node) {
  doc_["nodes"].push_back(node);
  int i = int(doc_["nodes"].size() - 1);
  doc_["scenes"][0]["nodes"].push_back(i);
  return i;
}

void GltfWriter::set_scene_extras(const nlohmann::json& extras) { doc_["scenes"][0]["extras"] = extras; }

std::string GltfWriter::write(const std::string& path) {
  nlohmann::json doc = doc_;
  doc["buffers"] = {{{"byteLength", bin_.size()},
                     {"uri", "data:application/octet-stream;base64," + base64(bin_)}}};
  if (doc["materials"].empty()) doc.erase("materials");
  return write_json(doc, path, 1);
}

std::string write_json(const nlohmann::json& doc, const std::string& path, int indent) {
  std::ofstream out(path);
  out << doc.dump(indent);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

namespace {
// The folders make_temp_dir made, removed when the test program exits (keep them
// to look at a failure with VKPHONG_KEEP_TEST_FILES=1).
struct TempDirs {
  std::vector<std::string> dirs;
  ~TempDirs() {
    const char* keep = std::getenv("VKPHONG_KEEP_TEST_FILES");
    if (keep && *keep && std::string(keep) != "0") return;
    for (const std::string& d : dirs) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace

std::string make_temp_dir(const std::string& tag) {
  TempDirs& registry = temp_dirs();  // constructed first, so destroyed after every user of the folders
  std::string pattern = ::testing::TempDir() + "vkphong_" + tag + "_XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  registry.dirs.emplace_back(buf.data());
  return registry.dirs.back();
}

}  // namespace vkphong::test
