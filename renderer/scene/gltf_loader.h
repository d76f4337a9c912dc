// glTF 2.0 (.gltf with external or data: buffers, .glb) to a Scene, following
// docs/scene-format.md. Every problem is a vkphong::Error naming the file and
// the offending object, e.g. "scene.gltf: accessors[3]: ...".
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/animation.h"
#include "scene/pose.h"
#include "scene/scene.h"

namespace vkphong {

struct LoadOptions {
  int scene = -1;  // glTF scene index; -1: the file's default scene, else scenes[0]
  // Limits that turn an absurd (or hostile) file into one clear error instead
  // of an exhausted machine (docs/robustness.md). Geometry bytes are what the
  // Scene holds (positions, normals, colours, indices, summed over instances);
  // the default 1 GiB is the smallest maxMemoryAllocationSize Vulkan allows.
  size_t max_geometry_bytes = size_t(1) << 30;
  size_t max_node_instances = size_t(1) << 20;  // node visits, summed over instances
  size_t max_file_bytes = size_t(0xffffffffu);   // the scene file and each external file
  // Decoded pixels of one texture image (16384 x 16384, the largest 2D image
  // lavapipe and most GPUs take), and the encoded bytes of one image file.
  uint64_t max_image_pixels = uint64_t(1) << 28;
  uint64_t max_image_file_bytes = uint64_t(1) << 29;
  // Leave texture images encoded (Texture::encoded; their sizes read and
  // checked): the upload decodes them straight into the device's memory. For
  // `render`, which uploads every texture before its first output; the Scene
  // then holds no texels for a CPU reader.
  bool decode_at_upload = false;
  // The pose load_gltf draws (docs/scene-format.md, "Animations"): by default
  // the file's first animation at t = 0.
  AnimationChoice animation;
  double time = 0.0;  // seconds
};

// A glTF file read, decoded and checked once, then drawn at any pose: a
// sequence of frames (render --times) builds one Scene per frame from it
// without reading the file again. Errors are load_gltf's.
class GltfSource {
 public:
  GltfSource(const std::string& path, const LoadOptions& options = {});
  GltfSource(const std::vector<unsigned char>& bytes, const std::string& name, const std::string& base_dir,
             const LoadOptions& options = {});
  ~GltfSource();
  GltfSource(const GltfSource&) = delete;
  GltfSource& operator=(const GltfSource&) = delete;

  const std::vector<Animation>& animations() const;
  // The scene with `choice`'s animations applied at `time` seconds (skins
  // and morph targets deformed on the host); the rest pose for none.
  Scene scene_at(const AnimationChoice& choice, double time) const;
  // The same, giving the Scene the source's texels instead of a copy (a load
  // holds no texture twice). Later poses have the same textures (sizes,
  // samplers, Scene::textures_id) without texels (Texture::rgba empty): for a
  // renderer that keeps the first upload (FrameRenderer::take_textures).
  Scene take_scene_at(const AnimationChoice& choice, double time);

 private:
  struct Parsed;
  void init(const std::string& path, const LoadOptions& options);
  Scene pose(const AnimationChoice& choice, double time, std::vector<Texture> textures) const;
  std::unique_ptr<Parsed> parsed_;
};

// GltfSource(path, options).scene_at(options.animation, options.time).
Scene load_gltf(const std::string& path, const LoadOptions& options = {});

// The same from bytes already in memory (the fuzzer's entry point). `name` is
// the path used in messages; external URIs resolve inside `base_dir` only
// (empty: the current directory).
Scene load_gltf_from_memory(const std::vector<unsigned char>& bytes, const std::string& name,
                            const std::string& base_dir, const LoadOptions& options = {});

}  // namespace vkphong
