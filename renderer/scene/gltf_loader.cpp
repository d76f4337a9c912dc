#include "scene/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"
#include "scene/normals.h"
#include "util/error.h"

namespace vkphong {
namespace fs = std::filesystem;
namespace {

const std::set<std::string> kSupportedExtensions = {"KHR_materials_common", "KHR_lights_punctual",
                                                    "KHR_materials_emissive_strength",
                                                    "KHR_texture_transform"};

// File access for tinygltf that resolves external URIs only inside the scene's
// own folder: no "~" or "$VAR" expansion (tinygltf's default uses wordexp), no
// absolute paths, no "../" escapes.
struct Sandbox {
  fs::path root;
};

std::string no_expansion(const std::string& path, void*) { return path; }

bool inside(const Sandbox& box, const std::string& path, fs::path& resolved) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return false;
  auto [r, q] = std::mismatch(box.root.begin(), box.root.end(), p.begin(), p.end());
  resolved = p;
  return r == box.root.end();
}

// A file outside the folder still "exists", so that tinygltf goes on to
// sandboxed_read, whose refusal names the rule ("File not found" would not).
bool sandboxed_exists(const std::string& path, void* user) {
  fs::path resolved;
  inside(*static_cast<Sandbox*>(user), path, resolved);
  std::error_code ec;
  return !resolved.empty() && fs::is_regular_file(resolved, ec);
}

bool sandboxed_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  fs::path resolved;
  if (!inside(*static_cast<Sandbox*>(user), path, resolved)) {
    *err = "refusing \"" + path + "\": external files must lie inside the scene's folder";
    return false;
  }
  std::ifstream f(resolved, std::ios::binary);
  if (!f) {
    *err = "cannot read \"" + path + "\"";
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "vkphong never writes through the loader";
  return false;
}

// tinygltf's base64 decoder stops at the first character outside the alphabet
// and keeps the prefix; accept only a payload that is base64 throughout.
bool strict_base64(const std::string& uri) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) return false;
  const std::string data = uri.substr(comma + 1);
  if (data.empty() || data.size() % 4 != 0) return false;
  size_t pad = 0;
  for (size_t i = 0; i < data.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == '=') {
      ++pad;
      continue;
    }
    if (pad || !(std::isalnum(c) || c == '+' || c == '/')) return false;
  }
  return pad <= 2;
}

glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& where) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[size_t(i)];  // column-major, as glTF
    return m;
  }
  if (!node.matrix.empty()) fail(ErrorKind::Input, where + ".matrix: expected 16 numbers");
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (node.translation.size() == 3)
    t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  if (node.rotation.size() == 4) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF: x, y, z, w
    double len = glm::length(q);
    if (!(len > 0.0)) fail(ErrorKind::Input, where + ".rotation: zero quaternion");
    r = glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return t * r * s;
}

// glTF cameras should carry no scale; drop any so the view is a rigid motion.
glm::dmat4 without_scale(glm::dmat4 m) {
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 axis(m[c]);
    double len = glm::length(axis);
    if (len > 0.0) m[c] = glm::dvec4(axis / len, 0.0);
  }
  return m;
}

Camera convert_camera(const tinygltf::Camera& src, int index) {
  const std::string where = "cameras[" + std::to_string(index) + "]";
  Camera c;
  c.name = src.name.empty() ? where : src.name;
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(ErrorKind::Input, where + "." + what + ": must be positive and finite");
  };
  if (src.type == "perspective") {
    const auto& p = src.perspective;
    c.projection = Camera::Projection::Perspective;
    positive(p.yfov, "perspective.yfov");
    if (p.yfov >= M_PI) fail(ErrorKind::Input, where + ".perspective.yfov: must be below pi");
    positive(p.znear, "perspective.znear");
    if (p.aspectRatio != 0.0) positive(p.aspectRatio, "perspective.aspectRatio");
    if (p.zfar != 0.0 && !(p.zfar > p.znear)) fail(ErrorKind::Input, where + ".perspective.zfar: must exceed znear");
    c.yfov = p.yfov;
    c.aspect_ratio = p.aspectRatio;
    c.znear = p.znear;
    c.zfar = p.zfar;
  } else if (src.type == "orthographic") {
    const auto& o = src.orthographic;
    c.projection = Camera::Projection::Orthographic;
    positive(std::abs(o.xmag), "orthographic.xmag");
    positive(std::abs(o.ymag), "orthographic.ymag");
    if (!(o.znear >= 0.0) || !(o.zfar > o.znear) || !std::isfinite(o.zfar))
      fail(ErrorKind::Input, where + ".orthographic: need 0 <= znear < zfar");
    c.xmag = std::abs(o.xmag);
    c.ymag = std::abs(o.ymag);
    c.znear = o.znear;
    c.zfar = o.zfar;
  } else {
    fail(ErrorKind::Input, where + ".type: unknown value \"" + src.type + "\" (perspective, orthographic)");
  }
  return c;
}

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

class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, Scene& scene) : model_(model), scene_(scene) {}

  void add_node(int index, const glm::dmat4& parent, std::vector<int>& path) {
    const std::string where = "nodes[" + std::to_string(index) + "]";
    if (index < 0 || size_t(index) >= model_.nodes.size()) fail(ErrorKind::Input, where + " does not exist");
    if (std::find(path.begin(), path.end(), index) != path.end())
      fail(ErrorKind::Input, where + ": node hierarchy has a cycle");
    if (path.size() > 1024) fail(ErrorKind::Input, where + ": node hierarchy is deeper than 1024");
    const tinygltf::Node& node = model_.nodes[size_t(index)];
    const glm::dmat4 world = parent * local_transform(node, where);
    path.push_back(index);

    if (node.mesh >= 0) add_mesh(node.mesh, world, where);
    else if (node.mesh < -1) fail(ErrorKind::Input, where + ".mesh: invalid index");
    if (node.camera >= 0) {
      if (size_t(node.camera) >= model_.cameras.size()) fail(ErrorKind::Input, where + ".camera: does not exist");
      Camera c = convert_camera(model_.cameras[size_t(node.camera)], node.camera);
      c.camera_to_world = without_scale(world);
      scene_.cameras.push_back(c);
    }
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext != node.extensions.end()) add_light(ext->second, world, where);
    if (node.skin >= 0) note_unsupported("skins");
    if (!node.weights.empty()) note_unsupported("morph targets");
    for (int child : node.children) add_node(child, world, path);
    path.pop_back();
  }

  void note_unsupported(const std::string& what) { unsupported_.insert(what); }
  const std::set<std::string>& unsupported() const { return unsupported_; }

 private:
  void add_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where) {
    const std::string at = where + ".extensions.KHR_lights_punctual.light";
    if (!ext.Has("light") || !ext.Get("light").IsInt()) fail(ErrorKind::Input, at + ": expected a light index");
    int li = ext.Get("light").Get<int>();
    if (li < 0 || size_t(li) >= model_.lights.size()) fail(ErrorKind::Input, at + ": light " + std::to_string(li) +
                                                                               " does not exist");
    for (const Light& l : place_light(convert_light(model_.lights[size_t(li)], li), world, where))
      scene_.lights.push_back(l);
  }

  void add_mesh(int mesh_index, const glm::dmat4& world, const std::string& node_where) {
    const std::string where = "meshes[" + std::to_string(mesh_index) + "]";
    if (size_t(mesh_index) >= model_.meshes.size()) fail(ErrorKind::Input, node_where + ".mesh: " + where + " does not exist");
    const tinygltf::Mesh& mesh = model_.meshes[size_t(mesh_index)];
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const tinygltf::Primitive& src = mesh.primitives[pi];
      const std::string at = where + ".primitives[" + std::to_string(pi) + "]";
      if (src.mode != TINYGLTF_MODE_TRIANGLES && src.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          src.mode != TINYGLTF_MODE_TRIANGLE_FAN && src.mode != -1) {
        note_unsupported("points and lines");
        continue;
      }
      if (!src.targets.empty()) note_unsupported("morph targets");
      if (src.extensions.count("KHR_draco_mesh_compression")) note_unsupported("Draco compression");
      auto pos = src.attributes.find("POSITION");
      if (pos == src.attributes.end()) fail(ErrorKind::Input, at + ": has no POSITION attribute");

      Primitive p;
      p.name = at;
      std::vector<float> positions = read_float_accessor(model_, pos->second, 3);
      const size_t count = positions.size() / 3;
      p.positions.resize(count);
      for (size_t i = 0; i < count; ++i) {
        glm::dvec4 v(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], 1.0);
        p.positions[i] = glm::vec3(world * v);
        if (!std::isfinite(p.positions[i].x) || !std::isfinite(p.positions[i].y) || !std::isfinite(p.positions[i].z))
          fail(ErrorKind::Input, "accessors[" + std::to_string(pos->second) + "]: position " + std::to_string(i) +
                                     " is not finite");
      }
      auto nrm = src.attributes.find("NORMAL");
      if (nrm != src.attributes.end()) {
        std::vector<float> normals = read_float_accessor(model_, nrm->second, 3);
        if (normals.size() != positions.size()) fail(ErrorKind::Input, at + ": NORMAL and POSITION counts differ");
        p.normals.resize(count);
        for (size_t i = 0; i < count; ++i)
          p.normals[i] = glm::vec3(normal_matrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
      }
      auto col = src.attributes.find("COLOR_0");
      if (col != src.attributes.end()) {
        const int comps = col->second >= 0 && size_t(col->second) < model_.accessors.size() &&
                                  model_.accessors[size_t(col->second)].type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
        std::vector<float> colors = read_float_accessor(model_, col->second, comps);
        if (colors.size() / size_t(comps) != count) fail(ErrorKind::Input, at + ": COLOR_0 and POSITION counts differ");
        p.colors.resize(count);
        for (size_t i = 0; i < count; ++i)
          p.colors[i] = glm::vec4(colors[comps * i], colors[comps * i + 1], colors[comps * i + 2],
                                  comps == 4 ? colors[comps * i + 3] : 1.0f);
      }
      // The texture coordinates the material's base colour texture reads.
      if (src.material >= 0 && size_t(src.material) < scene_.materials.size() &&
          scene_.materials[size_t(src.material)].base_texture >= 0) {
        const std::string set = "TEXCOORD_" + std::to_string(scene_.materials[size_t(src.material)].texcoord);
        auto uv = src.attributes.find(set);
        if (uv != src.attributes.end()) {
          std::vector<float> uvs = read_float_accessor(model_, uv->second, 2);
          if (uvs.size() / 2 != count) fail(ErrorKind::Input, at + ": " + set + " and POSITION counts differ");
          p.texcoords.resize(count);
          for (size_t i = 0; i < count; ++i) p.texcoords[i] = glm::vec2(uvs[2 * i], uvs[2 * i + 1]);
        } else {
          scene_.warnings.push_back(at + ": the material's texture needs " + set + ", which is missing; using (0, 0)");
        }
      }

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
      p.indices = triangle_list(src.mode == -1 ? TINYGLTF_MODE_TRIANGLES : src.mode, std::move(indices), at);
      // A mirroring transform turns counter-clockwise faces clockwise: restore the winding.
      if (mirrored)
        for (size_t t = 0; t + 2 < p.indices.size(); t += 3) std::swap(p.indices[t + 1], p.indices[t + 2]);

      if (p.normals.empty()) {
        generate_vertex_normals(p);
      } else if (size_t bad = repair_vertex_normals(p)) {
        scene_.warnings.push_back(at + ": " + std::to_string(bad) + " unusable normal(s) replaced by face normals");
      }

      if (src.material >= 0) {
        if (size_t(src.material) >= model_.materials.size()) fail(ErrorKind::Input, at + ".material: does not exist");
        p.material = uint32_t(src.material);
      } else {
        p.material = default_material_index();
      }
      if (!p.indices.empty()) scene_.primitives.push_back(std::move(p));
    }
  }

  uint32_t default_material_index() {
    if (default_material_ < 0) {
      default_material_ = int(scene_.materials.size());
      scene_.materials.push_back(default_material());
    }
    return uint32_t(default_material_);
  }

  const tinygltf::Model& model_;
  Scene& scene_;
  int default_material_ = -1;
  std::set<std::string> unsupported_;
};

tinygltf::Model parse_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(ErrorKind::Io, path + ": cannot read the file (missing or not a file)");
  if (fs::file_size(path, ec) == 0) fail(ErrorKind::Input, path + ": the file is empty");

  Sandbox box{fs::weakly_canonical(fs::absolute(path)).parent_path()};
  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks callbacks{&sandboxed_exists, &no_expansion, &sandboxed_read, &refuse_write, &box};
  loader.SetFsCallbacks(callbacks);
  loader.SetImageLoader(&decode_image, nullptr);

  unsigned char header[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  size_t got = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    got = std::fread(header, 1, 8, f);
    std::fclose(f);
  }
  const bool binary = got >= 4 && std::equal(header, header + 4, "glTF");
  if (binary) {
    // tinygltf does not check the container version.
    const uint32_t version = got < 8 ? 0 : uint32_t(header[4]) | uint32_t(header[5]) << 8 |
                                                uint32_t(header[6]) << 16 | uint32_t(header[7]) << 24;
    if (version != 2)
      fail(ErrorKind::Input, path + ": GLB container version " + std::to_string(version) + " (vkphong reads version 2)");
  }
  tinygltf::Model model;
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                   : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  if (!ok) {
    // tinygltf's messages can span lines; the command line promises one.
    std::string msg = err.empty() ? "not a valid glTF file" : err;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    while (!msg.empty() && msg.back() == ' ') msg.pop_back();
    fail(ErrorKind::Input, path + ": " + msg);
  }
  for (size_t i = 0; i < model.buffers.size(); ++i)
    if (tinygltf::IsDataURI(model.buffers[i].uri) && !strict_base64(model.buffers[i].uri))
      fail(ErrorKind::Input, path + ": buffers[" + std::to_string(i) + "].uri: the data: URI is not valid base64");
  return model;
}

}  // namespace

Scene load_gltf(const std::string& path, const LoadOptions& options) {
  tinygltf::Model model = parse_file(path);
  Scene scene;
  scene.source = path;
  auto fail_here = [&](const std::string& what) { fail(ErrorKind::Input, path + ": " + what); };
  try {
    for (const std::string& ext : model.extensionsRequired)
      if (!kSupportedExtensions.count(ext)) fail_here("extensionsRequired names \"" + ext + "\", which vkphong does not support");

    scene.textures = convert_textures(model);
    for (size_t i = 0; i < model.materials.size(); ++i)
      scene.materials.push_back(convert_material(model, int(i), scene.warnings));

    SceneBuilder builder(model, scene);
    std::vector<int> roots;
    int scene_index = options.scene >= 0 ? options.scene : (model.defaultScene >= 0 ? model.defaultScene : 0);
    if (options.scene >= 0 && size_t(options.scene) >= model.scenes.size())
      fail(ErrorKind::Usage, "--scene " + std::to_string(options.scene) + ": the file has " +
                                 std::to_string(model.scenes.size()) + " scene(s)");
    if (size_t(scene_index) < model.scenes.size()) {
      roots = model.scenes[size_t(scene_index)].nodes;
      scene.ambient = scene_ambient(model.scenes[size_t(scene_index)].extras,
                                    "scenes[" + std::to_string(scene_index) + "]");
    } else {
      // No scenes: glTF leaves it to the application; draw every root node.
      std::vector<bool> is_child(model.nodes.size(), false);
      for (const auto& n : model.nodes)
        for (int c : n.children)
          if (c >= 0 && size_t(c) < is_child.size()) is_child[size_t(c)] = true;
      for (size_t i = 0; i < model.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    }
    std::vector<int> path_stack;
    for (int root : roots) builder.add_node(root, glm::dmat4(1.0), path_stack);
    if (!model.animations.empty()) builder.note_unsupported("animations (the rest pose is drawn)");
    if (!builder.unsupported().empty()) {
      std::string list;
      for (const auto& u : builder.unsupported()) list += (list.empty() ? "" : ", ") + u;
      scene.warnings.push_back("not supported, ignored: " + list);
    }
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Usage) throw;
    if (std::string(e.what()).rfind(path + ":", 0) == 0) throw;
    fail(e.kind(), path + ": " + e.what());
  }

  if (scene.materials.empty()) scene.materials.push_back(default_material());
  scene.bounds_min = glm::dvec3(INFINITY);
  scene.bounds_max = glm::dvec3(-INFINITY);
  for (const Primitive& p : scene.primitives)
    for (const glm::vec3& v : p.positions) {
      scene.bounds_min = glm::min(scene.bounds_min, glm::dvec3(v));
      scene.bounds_max = glm::max(scene.bounds_max, glm::dvec3(v));
    }
  if (scene.primitives.empty()) scene.bounds_min = scene.bounds_max = glm::dvec3(0.0);
  return scene;
}

}  // namespace vkphong
