#include "scene/gltf_instancing.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/gltf_accessors.h"
#include "util/error.h"

namespace vkphong {
namespace {

// One attribute's accessor, checked against what the extension allows:
// TRANSLATION and SCALE VEC3, ROTATION VEC4 (a quaternion x, y, z, w); float,
// or with KHR_mesh_quantization the integer forms (normalized signed bytes and
// shorts for ROTATION; any byte or short for the others).
struct AttributeRule {
  const char* name;
  int type;
  bool rotation;
};

bool allowed_component(const tinygltf::Accessor& a, bool rotation) {
  const int c = a.componentType;
  if (c == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
  const bool signed_int = c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_SHORT;
  const bool unsigned_int = c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  return rotation ? signed_int && a.normalized : signed_int || unsigned_int;
}

// The attribute's values (`components` floats per instance), empty when the
// attribute is absent; its accessor index is reported in every error.
std::vector<float> read_attribute(const tinygltf::Model& model, const tinygltf::Value& attributes,
                                  const AttributeRule& rule, const std::string& where, size_t& count) {
  if (!attributes.Has(rule.name)) return {};
  const std::string at = where + ".extensions." + kGpuInstancing + ".attributes." + rule.name;
  const tinygltf::Value& v = attributes.Get(rule.name);
  if (!v.IsInt() && !v.IsNumber()) fail(ErrorKind::Input, at + ": expected an accessor index");
  const int index = v.GetNumberAsInt();
  if (index < 0 || size_t(index) >= model.accessors.size())
    fail(ErrorKind::Input, at + ": accessors[" + std::to_string(index) + "] does not exist");
  const tinygltf::Accessor& a = model.accessors[size_t(index)];
  const std::string acc = "accessors[" + std::to_string(index) + "] (" + rule.name + ")";
  if (a.type != rule.type)
    fail(ErrorKind::Input, acc + ": expected " + (rule.type == TINYGLTF_TYPE_VEC4 ? "VEC4" : "VEC3"));
  if (!allowed_component(a, rule.rotation))
    fail(ErrorKind::Input, acc + ": componentType " + std::to_string(a.componentType) + " is not allowed (" +
                               (rule.rotation ? "float or normalized byte/short" : "float, byte or short") + ")");
  const int components = rule.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
  std::vector<float> values = read_float_accessor(model, index, components);
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      fail(ErrorKind::Input, acc + ": instance " + std::to_string(i / size_t(components)) + " is not finite");
  const size_t n = values.size() / size_t(components);
  if (count != SIZE_MAX && n != count)
    fail(ErrorKind::Input, where + ".extensions." + kGpuInstancing + ": the attributes' counts differ (" +
                               std::to_string(count) + " and " + std::to_string(n) + " for " + rule.name + ")");
  count = n;
  return values;
}

}  // namespace

std::optional<std::vector<glm::dmat4>> read_gpu_instances(const tinygltf::Model& model, const tinygltf::Node& node,
                                                          const std::string& where) {
  const auto ext = node.extensions.find(kGpuInstancing);
  if (ext == node.extensions.end()) return std::nullopt;
  const std::string at = where + ".extensions." + kGpuInstancing;
  if (!ext->second.IsObject() || !ext->second.Has("attributes") || !ext->second.Get("attributes").IsObject())
    fail(ErrorKind::Input, at + ": expected an object with \"attributes\"");
  const tinygltf::Value& attributes = ext->second.Get("attributes");
  size_t count = SIZE_MAX;
  const std::vector<float> t = read_attribute(model, attributes, {"TRANSLATION", TINYGLTF_TYPE_VEC3, false}, where, count);
  const std::vector<float> r = read_attribute(model, attributes, {"ROTATION", TINYGLTF_TYPE_VEC4, true}, where, count);
  const std::vector<float> s = read_attribute(model, attributes, {"SCALE", TINYGLTF_TYPE_VEC3, false}, where, count);
  if (count == SIZE_MAX) fail(ErrorKind::Input, at + ": has none of TRANSLATION, ROTATION and SCALE");
  if (count == 0) fail(ErrorKind::Input, at + ": the attributes have no instances");
  std::vector<glm::dmat4> out(count);
  for (size_t i = 0; i < count; ++i) {
    glm::dmat4 m(1.0);
    if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
    if (!r.empty()) {
      const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);  // glTF: x, y, z, w
      const double len = glm::length(q);
      if (!(len > 0.0)) fail(ErrorKind::Input, at + ".attributes.ROTATION: instance " + std::to_string(i) + " is a zero quaternion");
      m = m * glm::mat4_cast(q / len);
    }
    if (!s.empty()) m = glm::scale(m, glm::dvec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
    out[i] = m;
  }
  return out;
}

}  // namespace vkphong
