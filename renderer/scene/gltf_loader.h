// glTF 2.0 (.gltf with external or data: buffers, .glb) to a Scene, following
// docs/scene-format.md. Every problem is a vkphong::Error naming the file and
// the offending object, e.g. "scene.gltf: accessors[3]: ...".
#pragma once

#include <string>

#include "scene/scene.h"

namespace vkphong {

struct LoadOptions {
  int scene = -1;  // glTF scene index; -1: the file's default scene, else scenes[0]
};

Scene load_gltf(const std::string& path, const LoadOptions& options = {});

}  // namespace vkphong
