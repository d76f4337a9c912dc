// The lights a node carries: KHR_lights_punctual (convert_light, place_light
// below; vkphong's extras.attenuation, spotExponent, shape) and KHR_materials_common lights,
// whose root extension is the light array itself (the glTF 2.0 sample
// models' form), an object whose "lights" is an array, or a dictionary keyed
// by ID (the glTF 1.0 form). An ambient light adds to the scene's ambient.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "scene/scene.h"

namespace vkphong {

// A distributed light (extras.shape): a rectangle in the node's local XY plane
// or a tube along local X, drawn as the sum of a grid of point samples.
struct LightShape {
  enum class Type : uint8_t { Point, Rect, Tube } type = Type::Point;
  glm::dvec2 size{0.0};      // rect: [w, h]; tube: [length, 0]
  glm::ivec2 samples{1, 1};  // rect: [u, v]; tube: [k, 1]
};

struct FileLight {
  Light light;      // in its node's local frame: at the origin, pointing along -Z
  LightShape shape;
};

FileLight convert_light(const tinygltf::Light& light, int index);

// The light in world space: its samples (one for a plain light), each carrying
// Il / count, placed by the node's world transform.
std::vector<Light> place_light(const FileLight& light, const glm::dmat4& world, const std::string& where);

// The scene's extras.ambient, or 0.
glm::dvec3 scene_ambient(const tinygltf::Value& extras, const std::string& where);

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
