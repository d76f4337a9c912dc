#include "scene/gltf_lights.h"

#include <algorithm>
#include <cmath>

#include "scene/gltf_materials.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {

NodeLights::NodeLights(const tinygltf::Model& model, Scene& scene) : model_(model), scene_(scene) {
  find_common_lights();
}

void NodeLights::add(const tinygltf::Node& node, const glm::dmat4& world, const std::string& where) {
  auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext != node.extensions.end()) add_light(ext->second, world, where);
  auto common = node.extensions.find("KHR_materials_common");
  if (common != node.extensions.end()) add_common_light(common->second, world, where);
}

void NodeLights::add_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where) {
  const std::string at = where + ".extensions.KHR_lights_punctual.light";
  if (!ext.Has("light") || !ext.Get("light").IsInt()) fail(ErrorKind::Input, at + ": expected a light index");
  int li = ext.Get("light").Get<int>();
  if (li < 0 || size_t(li) >= model_.lights.size()) fail(ErrorKind::Input, at + ": light " + std::to_string(li) +
                                                                             " does not exist");
  for (const Light& l : place_light(convert_light(model_.lights[size_t(li)], li), world, where))
    scene_.lights.push_back(l);
}

// A KHR_materials_common light, in world space like KHR_lights_punctual's.
void NodeLights::place_common_light(Light l, const glm::dmat4& world, const std::string& where) {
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
void NodeLights::find_common_lights() {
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

void NodeLights::add_common_light(const tinygltf::Value& ext, const glm::dmat4& world, const std::string& where) {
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

double NodeLights::common_number(const tinygltf::Value& params, const char* key, const char* alt, double fallback,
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
void NodeLights::convert_common_light(const tinygltf::Value& v, const std::string& where, Light& l, bool& ambient) {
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

}  // namespace vkphong
