#include "scene/gltf_loader.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <set>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "scene/gltf_buffers.h"
#include "scene/gltf_cameras.h"
#include "scene/gltf_compression.h"
#include "scene/gltf_document.h"
#include "scene/gltf_file_access.h"
#include "scene/gltf_glb.h"
#include "scene/gltf_images.h"
#include "scene/gltf_instancing.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_meshes.h"
#include "scene/gltf_animations.h"
#include "scene/gltf_pose.h"
#include "scene/gltf_image_based_light.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {
namespace fs = std::filesystem;
namespace {

bool supported(const std::string& ext) {
  static const std::set<std::string> always = {"KHR_materials_common", "KHR_lights_punctual",
                                                "KHR_materials_emissive_strength", "KHR_mesh_quantization",
                                                "KHR_texture_transform", "EXT_texture_webp",
                                                "KHR_materials_pbrSpecularGlossiness", "KHR_materials_unlit",
                                                "EXT_mesh_gpu_instancing", "EXT_lights_image_based"};
  if (always.count(ext)) return true;
  if (ext == "KHR_draco_mesh_compression") return have_draco();
  if (ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression") return have_meshopt();
  return false;
}

// What the one "not supported" warning calls an extension vkphong does not read.
std::string unsupported_label(const std::string& ext) {
  if (ext == "KHR_draco_mesh_compression") return "Draco compression (KHR_draco_mesh_compression)";
  if (ext == "KHR_texture_basisu") return "KTX2 textures (KHR_texture_basisu; the PNG/JPEG fallback is drawn where there is one)";
  if (ext == "EXT_meshopt_compression") return "meshopt compression (EXT_meshopt_compression)";
  return ext;
}

// The node hierarchy: transforms, instancing limits, and what each node carries.
class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& model, Scene& scene, const LoadOptions& options, const Pose& pose)
      : model_(model), scene_(scene), options_(options), pose_(pose), meshes_(model, scene, options, unsupported_),
        lights_(model, scene) {}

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
    const NodePose& posed = pose_.nodes[size_t(index)];
    const glm::dmat4 world = parent * posed.local();
    path.push_back(index);

    const auto instances = read_gpu_instances(model_, node, where);
    if (node.mesh >= 0)
      meshes_.add_mesh(node.mesh, world, where, instances ? &*instances : nullptr,
                       deform_of(node, posed, where));
    else if (node.mesh < -1) fail(ErrorKind::Input, where + ".mesh: invalid index");
    else if (instances) scene_.warnings.push_back(where + ": EXT_mesh_gpu_instancing on a node without a mesh; ignored");
    if (node.camera >= 0) {
      if (size_t(node.camera) >= model_.cameras.size()) fail(ErrorKind::Input, where + ".camera: does not exist");
      Camera c = convert_camera(model_.cameras[size_t(node.camera)], node.camera);
      c.camera_to_world = without_scale(world);
      scene_.cameras.push_back(c);
    }
    lights_.add(node, world, where);
    for (int child : node.children) add_node(child, world, path);
    path.pop_back();
  }

  // Counts the node instances the roots expand to before any is built, so a
  // few hundred bytes asking for 2^40 instances are refused at once instead of
  // after a million visits (each node's count is its subtree's, memoised and
  // saturated past the limit; cycles and depth are refused as add_node would).
  void check_instance_count(const std::vector<int>& roots) {
    std::vector<uint64_t> count(model_.nodes.size(), 0);  // 0: not counted yet
    std::vector<char> open(model_.nodes.size(), 0);
    uint64_t total = 0;
    for (int root : roots) {
      total = std::min(total + subtree_instances(root, count, open, 0), saturated());
      if (total > options_.max_node_instances)
        fail(ErrorKind::Input, "nodes[" + std::to_string(root) + "]: the node hierarchy expands to more than " +
                                   std::to_string(options_.max_node_instances) + " node instances");
    }
  }

  void note_unsupported(const std::string& what) { unsupported_.insert(what); }
  const std::set<std::string>& unsupported() const { return unsupported_; }

 private:
  // The node's weights and its skin's joint matrices under the pose, computed
  // once per skin and appended to the scene's (the GPU's joint palette) then.
  MeshDeform deform_of(const tinygltf::Node& node, const NodePose& posed, const std::string& where) {
    MeshDeform d{&posed.weights, nullptr};
    const int skin = node.skin;
    if (skin < 0) return d;
    if (size_t(skin) >= model_.skins.size()) fail(ErrorKind::Input, where + ".skin: does not exist");
    if (worlds_.empty()) worlds_ = node_world_transforms(model_, pose_);
    auto it = joints_.find(skin);
    if (it == joints_.end()) {
      it = joints_.emplace(skin, joint_matrices(model_, skin, worlds_)).first;
      if (scene_.joint_matrices.empty()) scene_.joint_matrices.push_back(glm::dmat4(1.0));  // [0]: the unskinned
      joint_base_[skin] = uint32_t(scene_.joint_matrices.size());
      scene_.joint_matrices.insert(scene_.joint_matrices.end(), it->second.begin(), it->second.end());
    }
    d.joints = &it->second;
    d.joint_base = joint_base_[skin];
    return d;
  }

  uint64_t saturated() const { return uint64_t(options_.max_node_instances) + 1; }

  uint64_t subtree_instances(int index, std::vector<uint64_t>& count, std::vector<char>& open, size_t depth) {
    const std::string where = "nodes[" + std::to_string(index) + "]";
    if (index < 0 || size_t(index) >= model_.nodes.size()) fail(ErrorKind::Input, where + " does not exist");
    if (open[size_t(index)]) fail(ErrorKind::Input, where + ": node hierarchy has a cycle");
    if (depth > 1024) fail(ErrorKind::Input, where + ": node hierarchy is deeper than 1024");
    if (count[size_t(index)]) return count[size_t(index)];
    open[size_t(index)] = 1;
    uint64_t n = 1;
    for (int child : model_.nodes[size_t(index)].children)
      n = std::min(n + subtree_instances(child, count, open, depth + 1), saturated());
    open[size_t(index)] = 0;
    return count[size_t(index)] = n;
  }

  const tinygltf::Model& model_;
  Scene& scene_;
  const LoadOptions& options_;
  const Pose& pose_;
  std::vector<glm::dmat4> worlds_;                  // every node's, for the joints
  std::map<int, std::vector<glm::dmat4>> joints_;   // by skin
  std::map<int, uint32_t> joint_base_;              // by skin: where its joints start in scene_.joint_matrices
  std::set<std::string> unsupported_;
  MeshReader meshes_;
  NodeLights lights_;
  size_t visits_ = 0;
};

// The scene file's bytes, judged before they are read: a GLB is read up to the
// length its header declares (refused first when that is past the file), and a
// file that is neither GLB nor starts like JSON is refused from its first bytes.
std::vector<unsigned char> read_scene_file(const std::string& path, const LoadOptions& options) {
  const uint64_t size = regular_file_size(path, path);
  if (size == 0) fail(ErrorKind::Input, path + ": the file is empty");
  if (size > options.max_file_bytes)
    fail(ErrorKind::Input, path + ": the file is too large (" + std::to_string(size) + " bytes)");
  std::vector<unsigned char> head = read_file_prefix(path, std::min<uint64_t>(size, 64), path);
  if (has_glb_magic(head.data(), head.size())) {
    if (head.size() < 12) return head;  // split_glb names what is missing
    const uint32_t length = le32(head.data() + 8);
    if (length > size)
      fail(ErrorKind::Input, path + ": GLB header length " + std::to_string(length) + " is past the end of the file (" +
                                 std::to_string(size) + " bytes)");
    return read_file_prefix(path, std::max<uint32_t>(length, 12), path);
  }
  size_t i = head.size() >= 3 && head[0] == 0xEF && head[1] == 0xBB && head[2] == 0xBF ? 3 : 0;
  while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\n' || head[i] == '\r')) ++i;
  if (i < head.size() && head[i] != '{') fail(ErrorKind::Input, path + ": not a glTF file (JSON or GLB)");
  return read_file_prefix(path, size, path);
}

// The text before the last '/'. Not at '\\' too, as tinygltf's GetBaseDir
// does: on POSIX a backslash is a byte of a file name, and "P/assets/..\\x.gltf"
// lies in P/assets, not in P (whose files it must not read).
std::string base_dir_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

bool refuse_exists(const std::string&, void*) { return false; }
std::string no_expansion(const std::string& path, void*) { return path; }
bool refuse_read(std::vector<unsigned char>*, std::string* err, const std::string&, void*) {
  *err = "vkphong reads external files itself";
  return false;
}
bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "vkphong never writes through the loader";
  return false;
}
// Images are decoded by gltf_images after parsing; tinygltf sees stand-ins only.
bool skip_image(tinygltf::Image*, int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

// Outside the anonymous namespace: GltfSource::Parsed holds one (GCC's -Wsubobject-linkage).
struct ParsedModel {
  tinygltf::Model model;
  std::vector<std::string> warnings;
  std::vector<fs::path> files;  // external files read (Scene::source_files)
  std::vector<std::shared_ptr<const EnvironmentMap>> image_based_lights;  // EXT_lights_image_based's, in order
  EncodedImages encoded;  // LoadOptions::decode_at_upload: the images left encoded, until convert_textures
};

namespace {

ParsedModel parse_bytes(const std::vector<unsigned char>& bytes, const std::string& path, const std::string& base_dir,
                        const LoadOptions& options) {
  if (bytes.empty()) fail(ErrorKind::Input, path + ": the file is empty");
  if (bytes.size() > options.max_file_bytes || bytes.size() > 0xffffffffu)
    fail(ErrorKind::Input, path + ": the file is too large (" + std::to_string(bytes.size()) + " bytes)");
  const bool glb = has_glb_magic(bytes.data(), bytes.size());
  GlbChunks chunks;
  if (glb) chunks = split_glb(bytes.data(), bytes.size(), path);
  else chunks.json = reinterpret_cast<const char*>(bytes.data()), chunks.json_size = bytes.size();
  const NormalizedDocument doc = normalize_document(chunks.json, chunks.json_size);

  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks callbacks{&refuse_exists, &no_expansion, &refuse_read, &refuse_write, nullptr};
  loader.SetFsCallbacks(callbacks);
  loader.SetImageLoader(&skip_image, nullptr);
  ParsedModel out;
  std::string err, warn;
  if (!loader.LoadASCIIFromString(&out.model, &err, &warn, doc.json.c_str(), unsigned(doc.json.size()), ""))
    fail(ErrorKind::Input, path + ": " + (err.empty() ? "not a valid glTF file" : printable(err)));
  restore(out.model, doc.side);

  const SceneFolder folder(base_dir);
  BufferSources from;
  from.folder = &folder;
  from.glb = glb;
  from.bin = chunks.bin;
  from.bin_size = chunks.bin_size;
  from.max_file_bytes = options.max_file_bytes;
  load_buffers(out.model, doc.side.buffers, from, out.warnings);
  decode_meshopt_views(out.model);
  decode_draco_primitives(out.model);
  out.encoded.scene_label = path;
  decode_texture_images(out.model, folder, {options.max_image_pixels, options.max_image_file_bytes}, out.warnings,
                        options.decode_at_upload ? &out.encoded : nullptr);
  out.image_based_lights = read_image_based_lights(out.model, folder, {options.max_image_pixels, options.max_image_file_bytes});
  out.files = folder.resolved();
  return out;
}

}  // namespace

namespace {

void check_required_extensions(const tinygltf::Model& model) {
  for (const std::string& ext : model.extensionsRequired)
    if (!supported(ext))
      fail(ErrorKind::Input, "extensionsRequired names " + quoted(ext) + ", which vkphong does not support" +
                                 (ext == "KHR_texture_basisu" ? " (KTX2 textures: convert them to PNG or JPEG)" : ""));
}

// The Scene for one pose. `textures`: convert_textures' (made once per file,
// since it takes the model's decoded texels).
Scene build_scene(const ParsedModel& parsed, std::vector<Texture> textures, const std::string& path,
                  const LoadOptions& options, const Pose& pose) {
  const tinygltf::Model& model = parsed.model;
  Scene scene;
  scene.source = path;
  scene.warnings = parsed.warnings;
  scene.textures = std::move(textures);
  for (size_t i = 0; i < model.materials.size(); ++i)
    scene.materials.push_back(convert_material(model, int(i), scene.warnings));
  assign_texture_encodings(scene.textures, scene.materials);

  SceneBuilder builder(model, scene, options, pose);
  std::vector<int> roots;
  int scene_index = options.scene >= 0 ? options.scene : (model.defaultScene >= 0 ? model.defaultScene : 0);
  if (options.scene >= 0 && size_t(options.scene) >= model.scenes.size())
    fail(ErrorKind::Usage, "--scene " + std::to_string(options.scene) + ": the file has " +
                               std::to_string(model.scenes.size()) + " scene(s)");
  if (size_t(scene_index) < model.scenes.size()) {
    roots = model.scenes[size_t(scene_index)].nodes;
    scene.ambient = scene_ambient(model.scenes[size_t(scene_index)].extras,
                                  "scenes[" + std::to_string(scene_index) + "]");
    scene.environment_light = scene_image_based_light(model, scene_index, parsed.image_based_lights.size());
    if (scene.environment_light >= 0) scene.environment = parsed.image_based_lights[size_t(scene.environment_light)];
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
  builder.check_instance_count(roots);
  for (int root : roots) builder.add_node(root, glm::dmat4(1.0), path_stack);
  for (const std::string& ext : model.extensionsUsed)
    if (!supported(ext)) builder.note_unsupported(unsupported_label(ext));
  if (!builder.unsupported().empty()) {
    std::string list;
    for (const auto& u : builder.unsupported()) list += (list.empty() ? "" : ", ") + u;
    scene.warnings.push_back(one_line("not supported, ignored: " + list));
  }

  if (scene.materials.empty()) scene.materials.push_back(default_material());
  scene.bounds_min = glm::dvec3(INFINITY);
  scene.bounds_max = glm::dvec3(-INFINITY);
  const auto include = [&](const glm::dvec3& v) {
    scene.bounds_min = glm::min(scene.bounds_min, v);
    scene.bounds_max = glm::max(scene.bounds_max, v);
  };
  for (const Primitive& p : scene.primitives) {
    if (p.instances.empty())
      for (const glm::vec3& v : p.positions) include(glm::dvec3(v));
    for (size_t i = 0; i < p.instances.size(); ++i)  // instanced: the boxes of the instances (a bound, not tight)
      for (const glm::dvec3& v : instance_box_corners(p, i)) include(v);
  }
  if (scene.primitives.empty()) scene.bounds_min = scene.bounds_max = glm::dvec3(0.0);
  return scene;
}

// Every failure leaves here as one vkphong::Error "path: detail", the detail
// one line of at most kMaxDetail characters; running out of memory is one too.
template <typename F>
auto guarded(const std::string& path, F&& load) -> decltype(load()) {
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

// What a GltfSource keeps between poses: the parsed file and its animations.
struct GltfSource::Parsed {
  ParsedModel parsed;
  std::string path;
  LoadOptions options;
  std::vector<Animation> animations;
  std::vector<std::string> animation_warnings;  // read_animations'
  Pose rest;
  std::vector<Texture> textures;  // convert_textures', copied into each pose's Scene (no texels once taken)
  uint64_t textures_id = 0;       // Scene::textures_id of every pose
};

GltfSource::GltfSource(const std::string& path, const LoadOptions& options) : parsed_(std::make_unique<Parsed>()) {
  guarded(path, [&] {
    const std::vector<unsigned char> bytes = read_scene_file(path, options);
    parsed_->parsed = parse_bytes(bytes, path, base_dir_of(path), options);
    parsed_->parsed.files.insert(parsed_->parsed.files.begin(), path);
    init(path, options);
  });
}

GltfSource::GltfSource(const std::vector<unsigned char>& bytes, const std::string& name, const std::string& base_dir,
                       const LoadOptions& options)
    : parsed_(std::make_unique<Parsed>()) {
  guarded(name, [&] {
    parsed_->parsed = parse_bytes(bytes, name, base_dir, options);
    parsed_->parsed.files.clear();  // from memory: no files were read
    init(name, options);
  });
}

GltfSource::~GltfSource() = default;

void GltfSource::init(const std::string& path, const LoadOptions& options) {
  parsed_->path = path;
  parsed_->options = options;
  check_required_extensions(parsed_->parsed.model);
  parsed_->textures = convert_textures(parsed_->parsed.model, parsed_->parsed.encoded.by_image);  // takes the texels
  parsed_->parsed.encoded = {};  // the textures hold what is left encoded
  static std::atomic<uint64_t> next_textures_id{1};
  parsed_->textures_id = next_textures_id++;
  parsed_->animations = read_animations(parsed_->parsed.model, parsed_->animation_warnings);
  parsed_->rest = rest_pose(parsed_->parsed.model);
}

const std::vector<Animation>& GltfSource::animations() const { return parsed_->animations; }

Scene GltfSource::scene_at(const AnimationChoice& choice, double time) const {
  return pose(choice, time, parsed_->textures);
}

Scene GltfSource::take_scene_at(const AnimationChoice& choice, double time) {
  std::vector<Texture> taken;
  for (Texture& kept : parsed_->textures) {  // what later poses keep: the texture without its texels
    std::vector<uint8_t> rgba = std::move(kept.rgba);
    std::shared_ptr<const EncodedTexels> encoded = std::move(kept.encoded);
    kept.rgba = {};
    kept.encoded = nullptr;
    taken.push_back(kept);
    taken.back().rgba = std::move(rgba);
    taken.back().encoded = std::move(encoded);
  }
  return pose(choice, time, std::move(taken));
}

Scene GltfSource::pose(const AnimationChoice& choice, double time, std::vector<Texture> textures) const {
  const Parsed& p = *parsed_;
  const std::vector<int> chosen = chosen_animations(choice, p.animations);  // a Usage error, not the file's
  return guarded(p.path, [&] {
    Pose pose = p.rest;
    for (int a : chosen) apply_animation(p.animations[size_t(a)], time, pose);
    Scene scene = build_scene(p.parsed, std::move(textures), p.path, p.options, pose);
    scene.warnings.insert(scene.warnings.begin() + std::min(scene.warnings.size(), p.parsed.warnings.size()),
                          p.animation_warnings.begin(), p.animation_warnings.end());
    scene.source_files = p.parsed.files;
    scene.textures_id = p.textures_id;
    scene.animations = summarize(p.parsed.model, p.animations);
    scene.pose = p.animations.empty() ? std::string() : describe(choice, p.animations) + " at t = " + format_seconds(time) + " s";
    return scene;
  });
}

Scene load_gltf(const std::string& path, const LoadOptions& options) {
  return GltfSource(path, options).take_scene_at(options.animation, options.time);
}

Scene load_gltf_from_memory(const std::vector<unsigned char>& bytes, const std::string& name,
                            const std::string& base_dir, const LoadOptions& options) {
  return GltfSource(bytes, name, base_dir, options).take_scene_at(options.animation, options.time);
}

}  // namespace vkphong
