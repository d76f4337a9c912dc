// glTF cameras (perspective, orthographic) to vkphong's Camera, every
// parameter checked ("cameras[i].perspective.yfov: must be below pi").
#pragma once

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/scene.h"

namespace vkphong {

Camera convert_camera(const tinygltf::Camera& src, int index);

// glTF cameras should carry no scale; drop any so the view is a rigid motion.
glm::dmat4 without_scale(glm::dmat4 m);

}  // namespace vkphong
