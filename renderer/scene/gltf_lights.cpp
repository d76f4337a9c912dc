#include "scene/gltf_lights.h"

#include <algorithm>
#include <cmath>

#include "scene/gltf_messages.h"
#include "scene/gltf_values.h"
#include "util/error.h"

namespace vkphong {
namespace {

int sample_count(const tinygltf::Value& v, const std::string& where) {
  const double n = json_number(v, where);
  if (n < 1.0 || n > 4096.0 || n != std::floor(n)) fail(ErrorKind::Input, where + ": must be an integer from 1 to 4096");
  return int(n);
}

LightShape parse_shape(const tinygltf::Value& shape, LightType type, const std::string& where) {
  LightShape out;
  if (!shape.IsObject() || !shape.Has("type") || !shape.Get("type").IsString())
    fail(ErrorKind::Input, where + ": expected an object with a \"type\" (rect, tube)");
  if (type == LightType::Directional) fail(ErrorKind::Input, where + ": a directional light has no shape");
  const std::string kind = shape.Get("type").Get<std::string>();
  if (kind == "rect") {
    out.type = LightShape::Type::Rect;
    auto size = json_numbers(shape.Get("size"), 2, where + ".size");
    if (size[0] < 0.0 || size[1] < 0.0) fail(ErrorKind::Input, where + ".size: must be non-negative");
    out.size = {size[0], size[1]};
    if (shape.Has("samples")) {
      const tinygltf::Value& s = shape.Get("samples");
      if (!s.IsArray() || s.ArrayLen() != 2) fail(ErrorKind::Input, where + ".samples: expected [u, v]");
      out.samples = {sample_count(s.Get(0), where + ".samples[0]"), sample_count(s.Get(1), where + ".samples[1]")};
    }
  } else if (kind == "tube") {
    out.type = LightShape::Type::Tube;
    out.size = {json_number(shape.Get("length"), where + ".length"), 0.0};
    if (out.size.x < 0.0) fail(ErrorKind::Input, where + ".length: must be non-negative");
    if (shape.Has("samples")) out.samples = {sample_count(shape.Get("samples"), where + ".samples"), 1};
  } else {
    fail(ErrorKind::Input, where + ".type: unknown value \"" + kind + "\" (rect, tube)");
  }
  if (out.samples.x * out.samples.y > 4096) fail(ErrorKind::Input, where + ".samples: more than 4096 in all");
  return out;
}

}  // namespace

std::vector<Light> place_light(const FileLight& file, const glm::dmat4& world, const std::string& where) {
  Light l = file.light;
  glm::dvec3 dir = glm::dvec3(world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  const double len = glm::length(dir);
  if (!(len > 0.0) && l.type != LightType::Point) fail(ErrorKind::Input, where + ": transform collapses the light's direction");
  l.direction = len > 0.0 ? dir / len : glm::dvec3(0, 0, -1);

  // Sample k of n along an axis of extent e: cell centres, symmetric about 0.
  auto offset = [](int k, int n, double e) { return ((k + 0.5) / n - 0.5) * e; };
  const glm::ivec2 n = file.shape.samples;
  const double count = double(n.x) * n.y;
  std::vector<Light> out;
  for (int j = 0; j < n.y; ++j)
    for (int i = 0; i < n.x; ++i) {
      Light sample = l;
      const glm::dvec3 local(offset(i, n.x, file.shape.size.x), offset(j, n.y, file.shape.size.y), 0.0);
      sample.position = glm::dvec3(world * glm::dvec4(local, 1.0));
      sample.intensity = l.intensity / count;
      out.push_back(sample);
    }
  return out;
}

FileLight convert_light(const tinygltf::Light& src, int index) {
  const std::string where = "KHR_lights_punctual.lights[" + std::to_string(index) + "]";
  FileLight file;
  Light& l = file.light;
  l.name = src.name.empty() ? where : src.name;
  if (src.type == "directional") l.type = LightType::Directional;
  else if (src.type == "point") l.type = LightType::Point;
  else if (src.type == "spot") l.type = LightType::Spot;
  else fail(ErrorKind::Input, where + ".type: unknown value \"" + src.type + "\" (directional, point, spot)");
  glm::dvec3 colour(1.0);
  if (src.color.size() == 3) colour = json_rgb(src.color);
  else if (!src.color.empty()) fail(ErrorKind::Input, where + ".color: expected 3 numbers");
  if (!std::isfinite(src.intensity) || src.intensity < 0.0)
    fail(ErrorKind::Input, where + ".intensity: must be finite and non-negative");
  l.intensity = colour * src.intensity;
  if (src.range < 0.0 || !std::isfinite(src.range)) fail(ErrorKind::Input, where + ".range: must be positive");
  l.range = src.range;
  l.inner_cone_angle = src.spot.innerConeAngle;
  l.outer_cone_angle = src.spot.outerConeAngle;
  if (l.type == LightType::Spot &&
      !(l.inner_cone_angle >= 0.0 && l.inner_cone_angle < l.outer_cone_angle && l.outer_cone_angle <= M_PI / 2 + 1e-12))
    fail(ErrorKind::Input, where + ".spot: need 0 <= innerConeAngle < outerConeAngle <= pi/2");

  const tinygltf::Value& extras = src.extras;
  if (extras.IsObject() && extras.Has("attenuation")) {
    auto a = json_numbers(extras.Get("attenuation"), 3, where + ".extras.attenuation");
    if (a[0] < 0.0 || a[1] < 0.0 || a[2] < 0.0)
      fail(ErrorKind::Input, where + ".extras.attenuation: coefficients must be non-negative");
    if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0)
      fail(ErrorKind::Input, where + ".extras.attenuation: a0 = a1 = a2 = 0 divides by zero");
    l.custom_attenuation = true;
    l.attenuation = {a[0], a[1], a[2]};
  }
  if (extras.IsObject() && extras.Has("spotExponent")) {
    double s = json_number(extras.Get("spotExponent"), where + ".extras.spotExponent");
    if (s < 0.0) fail(ErrorKind::Input, where + ".extras.spotExponent: must be non-negative");
    l.spot_exponent = s;
  }
  if (extras.IsObject() && extras.Has("shape")) file.shape = parse_shape(extras.Get("shape"), l.type, where + ".extras.shape");
  return file;
}

glm::dvec3 scene_ambient(const tinygltf::Value& extras, const std::string& where) {
  if (!extras.IsObject() || !extras.Has("ambient")) return glm::dvec3(0.0);
  auto a = json_numbers(extras.Get("ambient"), 3, where + ".extras.ambient");
  if (a[0] < 0.0 || a[1] < 0.0 || a[2] < 0.0) fail(ErrorKind::Input, where + ".extras.ambient: must be non-negative");
  return json_rgb(a);
}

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
