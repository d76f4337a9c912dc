// glTF 2.0 (.gltf with external or data: buffers, .glb) to a Scene, following
// docs/scene-format.md. Every problem is a vkphong::Error naming the file and
// the offending object, e.g. "scene.gltf: accessors[3]: ...".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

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
};

Scene load_gltf(const std::string& path, const LoadOptions& options = {});

// The same from bytes already in memory (the fuzzer's entry point). `name` is
// the path used in messages; external URIs resolve inside `base_dir` only
// (empty: the current directory).
Scene load_gltf_from_memory(const std::vector<unsigned char>& bytes, const std::string& name,
                            const std::string& base_dir, const LoadOptions& options = {});

}  // namespace vkphong
