// The lights a node carries: KHR_lights_punctual (converted by
// gltf_materials' convert_light/place_light) and KHR_materials_common lights,
// whose root extension is the light array itself (the glTF 2.0 sample
// models' form), an object whose "lights" is an array, or a dictionary keyed
// by ID (the glTF 1.0 form). An ambient light adds to the scene's ambient.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/scene.h"

namespace vkphong {

class NodeLights {
 public:
  NodeLights(const tinygltf::Model& model, Scene& scene);
  // The lights of `node`, placed by its world transform; `where` is "nodes[i]".
  void add(const tinygltf::Node& node, const glm::dmat4& world, const std::string& where);

 private:
  void add_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where);
  void place_common_light(Light l, const glm::dmat4& world, const std::string& where);
  void find_common_lights();
  void add_common_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where);
  static double common_number(const tinygltf::Value& params, const char* key, const char* alt, double fallback,
                              const std::string& where);
  static void convert_common_light(const tinygltf::Value& v, const std::string& where, Light& l, bool& ambient);

  const tinygltf::Model& model_;
  Scene& scene_;
  const tinygltf::Value* common_lights_ = nullptr;
  std::string common_where_;
};

}  // namespace vkphong
