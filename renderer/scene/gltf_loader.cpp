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
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"
#include "scene/normals.h"
#include "util/error.h"

namespace vkphong {
namespace fs = std::filesystem;
namespace {

const std::set<std::string> kSupportedExtensions = {"KHR_materials_common", "KHR_lights_punctual",
                                                    "KHR_materials_emissive_strength", "KHR_mesh_quantization",
                                                    "KHR_texture_transform"};

// What the one "not supported" warning calls an extension vkphong does not read.
std::string unsupported_label(const std::string& ext) {
  if (ext == "KHR_draco_mesh_compression") return "Draco compression (KHR_draco_mesh_compression)";
  if (ext == "KHR_texture_basisu") return "KTX2 textures (KHR_texture_basisu)";
  if (ext == "EXT_meshopt_compression") return "meshopt compression (EXT_meshopt_compression)";
  return ext;
}

// Error details (everything after "file: ") are one line of at most this many
// characters: a data: URI quoted by tinygltf would otherwise make a megabyte line.
constexpr size_t kMaxDetail = 300;

std::string one_line(std::string msg) {
  for (char& c : msg)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!msg.empty() && msg.back() == ' ') msg.pop_back();
  if (msg.size() > kMaxDetail) {
    size_t cut = kMaxDetail;
    while (cut > 0 && (static_cast<unsigned char>(msg[cut]) & 0xC0) == 0x80) --cut;  // keep UTF-8 whole
    msg = msg.substr(0, cut) + "...";
  }
  return msg;
}

// A user string quoted in a message, already short.
std::string quoted(const std::string& s) {
  return "\"" + (s.size() > 80 ? s.substr(0, 80) + "..." : s) + "\"";
}

// File access for tinygltf that resolves external URIs only inside the scene's
// own folder: no "~" or "$VAR" expansion (tinygltf's default uses wordexp), no
// absolute paths, no "../" escapes, and not tinygltf's second search place,
// the current directory. check_uris() refuses the first two by name before
// tinygltf sees them; these callbacks are the second line (symlinks).
struct Sandbox {
  fs::path root;       // canonical scene folder
  std::string prefix;  // what tinygltf puts before a URI when it looks in the scene folder ("" or "dir/")
  size_t max_file_bytes = 0;
  std::vector<fs::path>* read_files = nullptr;  // Scene::source_files: each file read, resolved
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
// tinygltf's second candidate, "./" + uri (the current directory), does not.
bool sandboxed_exists(const std::string& path, void* user) {
  const Sandbox& box = *static_cast<Sandbox*>(user);
  if (path.compare(0, box.prefix.size(), box.prefix) != 0) return false;
  fs::path resolved;
  inside(box, path, resolved);
  std::error_code ec;
  return !resolved.empty() && fs::is_regular_file(resolved, ec);
}

bool sandboxed_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const Sandbox& box = *static_cast<Sandbox*>(user);
  fs::path resolved;
  if (!inside(box, path, resolved)) {
    *err = "refusing " + quoted(path) + ": external files must lie inside the scene's folder";
    return false;
  }
  std::error_code ec;
  const auto size = fs::file_size(resolved, ec);
  if (ec) {
    *err = "cannot read " + quoted(path);
    return false;
  }
  if (size > box.max_file_bytes) {
    *err = quoted(path) + " is too large (" + std::to_string(size) + " bytes)";
    return false;
  }
  std::ifstream f(resolved, std::ios::binary);
  if (!f) {
    *err = "cannot read " + quoted(path);
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  if (box.read_files) box.read_files->push_back(resolved);
  return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "vkphong never writes through the loader";
  return false;
}

// tinygltf url-decodes a URI before it opens the file; check what it will open.
std::string url_decoded(const std::string& s) {
  auto hex = [](unsigned char c) -> unsigned char {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && s.size() > i + 2) {
      out += char((hex(static_cast<unsigned char>(s[i + 1])) << 4) | hex(static_cast<unsigned char>(s[i + 2])));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// An external URI must name a file in the scene's folder or below it.
void check_external_uri(const std::string& uri, const std::string& where) {
  const std::string path = url_decoded(uri);
  const std::string rule = ": external files must lie inside the scene's folder";
  if (path.find('\0') != std::string::npos) fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + rule);
  const bool absolute = !path.empty() && (path[0] == '/' || path[0] == '\\');
  const bool drive = path.size() >= 2 && std::isalpha(static_cast<unsigned char>(path[0])) && path[1] == ':';
  if (absolute || drive)
    fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", an absolute path" + rule);
  if (path.find("://") != std::string::npos)
    fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", a URL" + rule);
  long depth = 0;
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find_first_of("/\\", start);
    if (end == std::string::npos) end = path.size();
    const std::string part = path.substr(start, end - start);
    if (part == "..") {
      if (--depth < 0) fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", a \"../\" escape" + rule);
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
}

// JSON nested deeper than this is refused before any parser recurses into it
// (tinygltf converts extras and extensions recursively).
constexpr int kMaxJsonDepth = 256;

void check_json_depth(const char* text, size_t size, const std::string& where) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < size; ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        fail(ErrorKind::Input, where + "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// Before tinygltf reads anything external: every buffer and image URI that is
// not a data: URI is checked against the sandbox rule, so that an absolute path
// or an escape is refused by name (tinygltf would say "File not found", or look
// in the current directory). JSON that does not parse is left to tinygltf's message.
// nlohmann JSON as a tinygltf::Value (depth already bounded by check_json_depth).
tinygltf::Value to_value(const nlohmann::json& j) {
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer() && j.get<int64_t>() >= INT32_MIN && j.get<int64_t>() <= INT32_MAX)
    return tinygltf::Value(int(j.get<int64_t>()));
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& e : j) a.push_back(to_value(e));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = to_value(it.value());
    return tinygltf::Value(std::move(o));
  }
  return tinygltf::Value();
}

// What the pre-pass keeps that tinygltf drops: the root
// extensions.KHR_materials_common when it is an array (tinygltf keeps object
// extensions only), as the sample models' MaterialsCommon files write it.
struct PrePass {
  tinygltf::Value common_lights;
};

PrePass check_uris(const char* text, size_t size) {
  PrePass out;
  const nlohmann::json doc = nlohmann::json::parse(text, text + size, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) return out;
  auto ext = doc.find("extensions");
  if (ext != doc.end() && ext->is_object()) {
    auto common = ext->find("KHR_materials_common");
    if (common != ext->end() && common->is_array()) out.common_lights = to_value(*common);
  }
  for (const char* kind : {"buffers", "images"}) {
    auto list = doc.find(kind);
    if (list == doc.end() || !list->is_array()) continue;
    for (size_t i = 0; i < list->size(); ++i) {
      const nlohmann::json& item = (*list)[i];
      if (!item.is_object()) continue;
      auto uri = item.find("uri");
      if (uri == item.end() || !uri->is_string()) continue;
      const std::string& u = uri->get_ref<const std::string&>();
      if (!tinygltf::IsDataURI(u)) check_external_uri(u, std::string(kind) + "[" + std::to_string(i) + "].uri");
    }
  }
  return out;
}

uint32_t le32(const unsigned char* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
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
  SceneBuilder(const tinygltf::Model& model, Scene& scene, const LoadOptions& options)
      : model_(model), scene_(scene), options_(options) {
    find_common_lights();
  }

  void add_node(int index, const glm::dmat4& parent, std::vector<int>& path) {
    const std::string where = "nodes[" + std::to_string(index) + "]";
    if (index < 0 || size_t(index) >= model_.nodes.size()) fail(ErrorKind::Input, where + " does not exist");
    if (std::find(path.begin(), path.end(), index) != path.end())
      fail(ErrorKind::Input, where + ": node hierarchy has a cycle");
    if (path.size() > 1024) fail(ErrorKind::Input, where + ": node hierarchy is deeper than 1024");
    // A node listed twice as a child is instanced twice; nested, that doubles per
    // level, so a few hundred bytes can ask for 2^100 instances.
    if (++visits_ > options_.max_node_instances)
      fail(ErrorKind::Input, where + ": the node hierarchy expands to more than " +
                                 std::to_string(options_.max_node_instances) + " node instances");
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
    auto common = node.extensions.find("KHR_materials_common");
    if (common != node.extensions.end()) add_common_light(common->second, world, where);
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

  // A KHR_materials_common light, in world space like KHR_lights_punctual's.
  void place_common_light(Light l, const glm::dmat4& world, const std::string& where) {
    l.position = glm::dvec3(world[3]);
    glm::dvec3 dir = glm::dvec3(world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    double len = glm::length(dir);
    if (!(len > 0.0) && l.type != LightType::Point) fail(ErrorKind::Input, where + ": transform collapses the light's direction");
    l.direction = len > 0.0 ? dir / len : glm::dvec3(0, 0, -1);
    scene_.lights.push_back(l);
  }

  // KHR_materials_common lights (docs/scene-format.md): the root extension is
  // the light array itself (the glTF 2.0 sample models' form), or an object
  // whose "lights" is an array, or a dictionary keyed by ID (the glTF 1.0 form).
  void find_common_lights() {
    auto it = model_.extensions.find("KHR_materials_common");
    if (it == model_.extensions.end()) return;
    const tinygltf::Value& ext = it->second;
    if (ext.IsArray()) {
      common_lights_ = &ext;
      common_where_ = "extensions.KHR_materials_common";
    } else if (ext.IsObject() && ext.Has("lights")) {
      common_lights_ = &ext.Get("lights");
      common_where_ = "extensions.KHR_materials_common.lights";
      if (!common_lights_->IsArray() && !common_lights_->IsObject())
        fail(ErrorKind::Input, common_where_ + ": expected an array or an object of lights");
    }
  }

  void add_common_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where) {
    const std::string at = where + ".extensions.KHR_materials_common";
    if (!ext.IsObject()) fail(ErrorKind::Input, at + ": expected an object");
    if (!ext.Has("light")) return;  // the extension on a node without a light: nothing to place
    const tinygltf::Value& ref = ext.Get("light");
    const tinygltf::Value* light = nullptr;
    std::string lwhere = "the light";
    if (ref.IsInt() && common_lights_ && common_lights_->IsArray()) {
      const int li = ref.Get<int>();
      lwhere = common_where_ + "[" + std::to_string(li) + "]";
      if (li >= 0 && size_t(li) < common_lights_->ArrayLen()) light = &common_lights_->Get(li);
    } else if (ref.IsString() && common_lights_ && common_lights_->IsObject()) {
      const std::string& id = ref.Get<std::string>();
      lwhere = common_where_ + "." + quoted(id);
      if (common_lights_->Has(id)) light = &common_lights_->Get(id);
    } else if (!ref.IsInt() && !ref.IsString()) {
      fail(ErrorKind::Input, at + ".light: expected a light index");
    }
    if (!light) fail(ErrorKind::Input, at + ".light: " + lwhere + " does not exist");
    Light l;
    bool ambient = false;
    convert_common_light(*light, lwhere, l, ambient);
    if (ambient) scene_.ambient += l.intensity;
    else place_common_light(l, world, where);
  }

  static double common_number(const tinygltf::Value& params, const char* key, const char* alt, double fallback,
                              const std::string& where) {
    const char* k = params.Has(key) ? key : (alt && params.Has(alt) ? alt : nullptr);
    if (!k) return fallback;
    const tinygltf::Value& v = params.Get(k);
    if (!v.IsNumber()) fail(ErrorKind::Input, where + "." + k + ": expected a number");
    const double d = v.GetNumberAsDouble();
    if (!std::isfinite(d)) fail(ErrorKind::Input, where + "." + k + ": not finite");
    return d;
  }

  // One light of the extension: `type` names the object holding its parameters.
  static void convert_common_light(const tinygltf::Value& v, const std::string& where, Light& l, bool& ambient) {
    if (!v.IsObject()) fail(ErrorKind::Input, where + ": expected an object");
    if (!v.Has("type") || !v.Get("type").IsString()) fail(ErrorKind::Input, where + ".type: expected a string");
    const std::string type = v.Get("type").Get<std::string>();
    l.name = v.Has("name") && v.Get("name").IsString() ? v.Get("name").Get<std::string>() : where;
    if (type == "ambient") ambient = true;
    else if (type == "directional") l.type = LightType::Directional;
    else if (type == "point") l.type = LightType::Point;
    else if (type == "spot") l.type = LightType::Spot;
    else fail(ErrorKind::Input, where + ".type: unknown value " + quoted(type) + " (ambient, directional, point, spot)");
    static const tinygltf::Value empty;
    const tinygltf::Value& params = v.Has(type) ? v.Get(type) : empty;
    const std::string at = where + "." + type;
    if (v.Has(type) && !params.IsObject()) fail(ErrorKind::Input, at + ": expected an object");

    glm::dvec3 colour(1.0);  // the extension's schema default
    if (params.Has("color")) {
      const tinygltf::Value& c = params.Get("color");
      if (!c.IsArray() || (c.ArrayLen() != 3 && c.ArrayLen() != 4))
        fail(ErrorKind::Input, at + ".color: expected 3 or 4 numbers");
      for (int i = 0; i < 3; ++i) {
        const tinygltf::Value& e = c.Get(i);
        if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble()) || e.GetNumberAsDouble() < 0.0)
          fail(ErrorKind::Input, at + ".color[" + std::to_string(i) + "]: expected a finite non-negative number");
        colour[i] = e.GetNumberAsDouble();
      }
    }
    l.intensity = colour;
    if (ambient || l.type == LightType::Directional) return;

    // Attenuation 1 / (c + l d + q d^2), with the schema's defaults 1, 0, 0.
    const double c = common_number(params, "constantAttenuation", nullptr, 1.0, at);
    const double lin = common_number(params, "linearAttenuation", nullptr, 0.0, at);
    const double q = common_number(params, "quadraticAttenuation", nullptr, 0.0, at);
    if (c < 0.0 || lin < 0.0 || q < 0.0) fail(ErrorKind::Input, at + ": attenuation coefficients must be non-negative");
    if (c == 0.0 && lin == 0.0 && q == 0.0)
      fail(ErrorKind::Input, at + ": constantAttenuation = linearAttenuation = quadraticAttenuation = 0 divides by zero");
    l.custom_attenuation = true;
    l.attenuation = {c, lin, q};
    if (common_number(params, "distance", nullptr, 0.0, at) < 0.0) fail(ErrorKind::Input, at + ".distance: must be non-negative");
    if (l.type != LightType::Spot) return;

    // falloffAngle is the cone's full apex angle (COLLADA's falloff_angle, whose
    // default of 180 degrees is the schema's pi): the outer cone is half of it.
    const double angle = common_number(params, "falloffAngle", "fallOffAngle", M_PI, at);
    if (!(angle > 0.0 && angle <= M_PI + 1e-12)) fail(ErrorKind::Input, at + ".falloffAngle: need 0 < falloffAngle <= pi");
    const double exponent = common_number(params, "falloffExponent", "fallOffExponent", 0.0, at);
    if (exponent < 0.0) fail(ErrorKind::Input, at + ".falloffExponent: must be non-negative");
    l.inner_cone_angle = 0.0;
    l.outer_cone_angle = std::min(angle / 2.0, M_PI / 2);
    l.spot_exponent = exponent;
  }

  // Geometry the Scene will hold, charged before it is read.
  void charge(size_t count, size_t bytes_per_element, const std::string& where) {
    const size_t limit = options_.max_geometry_bytes;
    if (bytes_per_element && count > (limit - std::min(limit, used_)) / bytes_per_element)
      fail(ErrorKind::Input, where + ": the scene needs more than " + std::to_string(limit >> 20) +
                                 " MiB of geometry, vkphong's limit (docs/robustness.md)");
    used_ += count * bytes_per_element;
  }

  size_t accessor_count(int index) const {
    return index >= 0 && size_t(index) < model_.accessors.size() ? model_.accessors[size_t(index)].count : 0;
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
      if (src.extensions.count("KHR_draco_mesh_compression")) {
        // Its accessors hold no data of their own: skip the primitive, draw the rest.
        note_unsupported(unsupported_label("KHR_draco_mesh_compression"));
        continue;
      }
      auto pos = src.attributes.find("POSITION");
      if (pos == src.attributes.end()) fail(ErrorKind::Input, at + ": has no POSITION attribute");
      // Positions and normals (12 bytes each), colours (16), and the temporaries while reading.
      const size_t vertices = accessor_count(pos->second);
      charge(vertices, src.attributes.count("COLOR_0") ? 56 : 40, "accessors[" + std::to_string(pos->second) + "]");
      // Indices: a strip or fan of n becomes up to 3n, plus the index array read.
      const size_t index_count = src.indices >= 0 ? accessor_count(src.indices) : vertices;
      charge(index_count, 16, src.indices >= 0 ? "accessors[" + std::to_string(src.indices) + "]" : at);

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
  const LoadOptions& options_;
  const tinygltf::Value* common_lights_ = nullptr;
  std::string common_where_;
  size_t visits_ = 0;
  size_t used_ = 0;
  int default_material_ = -1;
  std::set<std::string> unsupported_;
};

std::vector<unsigned char> read_scene_file(const std::string& path, const LoadOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(ErrorKind::Io, path + ": cannot read the file (missing or not a file)");
  const auto size = fs::file_size(path, ec);
  if (ec) fail(ErrorKind::Io, path + ": cannot read the file");
  if (size > options.max_file_bytes)
    fail(ErrorKind::Input, path + ": the file is too large (" + std::to_string(size) + " bytes)");
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(ErrorKind::Io, path + ": cannot read the file");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) fail(ErrorKind::Io, path + ": cannot read the file");
  return bytes;
}

// tinygltf's GetBaseDir: the text before the last slash; it joins it with "/".
std::string tinygltf_base_dir(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

tinygltf::Model parse_bytes(const std::vector<unsigned char>& bytes, const std::string& path,
                            const std::string& base_dir, const LoadOptions& options,
                            std::vector<fs::path>* read_files = nullptr) {
  if (bytes.empty()) fail(ErrorKind::Input, path + ": the file is empty");
  if (bytes.size() > options.max_file_bytes || bytes.size() > 0xffffffffu)
    fail(ErrorKind::Input, path + ": the file is too large (" + std::to_string(bytes.size()) + " bytes)");

  const bool binary = bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF");
  const char* json_text = reinterpret_cast<const char*>(bytes.data());
  size_t json_size = bytes.size();
  if (binary) {
    // tinygltf does not check the container version.
    const uint32_t version = bytes.size() < 8 ? 0 : le32(bytes.data() + 4);
    if (version != 2)
      fail(ErrorKind::Input, path + ": GLB container version " + std::to_string(version) + " (vkphong reads version 2)");
    if (bytes.size() < 20) fail(ErrorKind::Input, path + ": GLB header is truncated (" + std::to_string(bytes.size()) +
                                                      " bytes; the header and first chunk header need 20)");
    const uint32_t length = le32(bytes.data() + 8), chunk0 = le32(bytes.data() + 12), type0 = le32(bytes.data() + 16);
    if (length > bytes.size())
      fail(ErrorKind::Input, path + ": GLB header length " + std::to_string(length) + " is past the end of the file (" +
                                 std::to_string(bytes.size()) + " bytes)");
    if (type0 != 0x4E4F534A) fail(ErrorKind::Input, path + ": GLB chunk 0 is not JSON");
    if (uint64_t(chunk0) + 20 > length)
      fail(ErrorKind::Input, path + ": GLB JSON chunk length " + std::to_string(chunk0) + " runs past the container length " +
                                 std::to_string(length));
    json_text += 20;
    json_size = chunk0;
  }
  check_json_depth(json_text, json_size, path + ": ");
  PrePass pre;
  try {
    pre = check_uris(json_text, json_size);
  } catch (const Error& e) {
    fail(e.kind(), path + ": " + e.what());
  }

  const std::string base = base_dir;
  Sandbox box;
  std::error_code ec;
  box.root = fs::weakly_canonical(fs::absolute(base.empty() ? fs::path(".") : fs::path(base)), ec);
  if (ec) fail(ErrorKind::Io, path + ": cannot resolve the scene's folder");
  box.prefix = base.empty() ? std::string() : (base.back() == '/' ? base : base + "/");
  box.max_file_bytes = options.max_file_bytes;
  box.read_files = read_files;
  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks callbacks{&sandboxed_exists, &no_expansion, &sandboxed_read, &refuse_write, &box};
  loader.SetFsCallbacks(callbacks);
  loader.SetImageLoader(&decode_image, nullptr);

  tinygltf::Model model;
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base)
                   : loader.LoadASCIIFromString(&model, &err, &warn, json_text, unsigned(json_size), base);
  if (!ok) fail(ErrorKind::Input, path + ": " + (err.empty() ? "not a valid glTF file" : err));
  for (size_t i = 0; i < model.buffers.size(); ++i)
    if (tinygltf::IsDataURI(model.buffers[i].uri) && !strict_base64(model.buffers[i].uri))
      fail(ErrorKind::Input, path + ": buffers[" + std::to_string(i) + "].uri: the data: URI is not valid base64");
  if (pre.common_lights.IsArray()) model.extensions["KHR_materials_common"] = std::move(pre.common_lights);
  return model;
}

}  // namespace

namespace {

Scene build_scene(const tinygltf::Model& model, const std::string& path, const LoadOptions& options) {
  Scene scene;
  scene.source = path;
  for (const std::string& ext : model.extensionsRequired)
    if (!kSupportedExtensions.count(ext))
      fail(ErrorKind::Input, "extensionsRequired names " + quoted(ext) + ", which vkphong does not support");

  scene.textures = convert_textures(model);
  for (size_t i = 0; i < model.materials.size(); ++i)
    scene.materials.push_back(convert_material(model, int(i), scene.warnings));

  SceneBuilder builder(model, scene, options);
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
  if (!model.skins.empty()) builder.note_unsupported("skins");
  for (const std::string& ext : model.extensionsUsed)
    if (!kSupportedExtensions.count(ext)) builder.note_unsupported(unsupported_label(ext));
  if (!builder.unsupported().empty()) {
    std::string list;
    for (const auto& u : builder.unsupported()) list += (list.empty() ? "" : ", ") + u;
    scene.warnings.push_back(one_line("not supported, ignored: " + list));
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

// Every failure leaves here as one vkphong::Error "path: detail", the detail
// one line of at most kMaxDetail characters; running out of memory is one too.
template <typename F>
Scene guarded(const std::string& path, F&& load) {
  try {
    return load();
  } catch (const Error& e) {
    std::string what = e.what();
    if (e.kind() == ErrorKind::Usage) fail(e.kind(), one_line(what));
    if (what.rfind(path + ": ", 0) == 0) what = what.substr(path.size() + 2);
    fail(e.kind(), path + ": " + one_line(what));
  } catch (const std::bad_alloc&) {
    fail(ErrorKind::Input, path + ": the scene is too large for memory");
  } catch (const std::length_error&) {
    fail(ErrorKind::Input, path + ": the scene is too large for memory");
  }
}

}  // namespace

Scene load_gltf(const std::string& path, const LoadOptions& options) {
  return guarded(path, [&] {
    const std::vector<unsigned char> bytes = read_scene_file(path, options);
    std::vector<fs::path> files = {path};
    Scene scene = build_scene(parse_bytes(bytes, path, tinygltf_base_dir(path), options, &files), path, options);
    scene.source_files = std::move(files);
    return scene;
  });
}

Scene load_gltf_from_memory(const std::vector<unsigned char>& bytes, const std::string& name,
                            const std::string& base_dir, const LoadOptions& options) {
  return guarded(name, [&] { return build_scene(parse_bytes(bytes, name, base_dir, options), name, options); });
}

}  // namespace vkphong
