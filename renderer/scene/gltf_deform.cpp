#include "scene/gltf_deform.h"

#include <cmath>
#include <map>

#include "scene/gltf_accessors.h"
#include "util/error.h"

namespace vkphong {
namespace {

// targets[k].name read as `components` per vertex, checked against the vertex count.
std::vector<float> read_target(const tinygltf::Model& model, const std::map<std::string, int>& target, const char* name,
                               size_t count, const std::string& at) {
  auto it = target.find(name);
  if (it == target.end()) return {};
  std::vector<float> d = read_float_accessor(model, it->second, 3);
  if (d.size() != 3 * count) fail(ErrorKind::Input, at + "." + name + ": count differs from POSITION's");
  for (float f : d)
    if (!std::isfinite(f)) fail(ErrorKind::Input, at + "." + name + ": a delta is not finite");
  return d;
}

// det(m) * inverse(transpose(m)), defined even where m is singular.
glm::dmat3 cofactor(const glm::dmat3& m) { return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])); }

}  // namespace

void apply_morph_targets(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::vector<double>& weights,
                         VertexArrays& v, const std::string& at) {
  const size_t count = v.positions.size();
  for (size_t k = 0; k < prim.targets.size() && k < weights.size(); ++k) {
    const double w = weights[k];
    if (w == 0.0 || !std::isfinite(w)) continue;  // the loader warns about non-finite weights
    const std::string tat = at + ".targets[" + std::to_string(k) + "]";
    const std::vector<float> dp = read_target(model, prim.targets[k], "POSITION", count, tat);
    for (size_t i = 0; i < dp.size() / 3; ++i) v.positions[i] += w * glm::dvec3(dp[3 * i], dp[3 * i + 1], dp[3 * i + 2]);
    if (!v.normals.empty()) {
      const std::vector<float> dn = read_target(model, prim.targets[k], "NORMAL", count, tat);
      for (size_t i = 0; i < dn.size() / 3; ++i) v.normals[i] += w * glm::dvec3(dn[3 * i], dn[3 * i + 1], dn[3 * i + 2]);
    }
    if (!v.tangents.empty()) {  // TANGENT deltas are xyz; the handedness stays
      const std::vector<float> dt = read_target(model, prim.targets[k], "TANGENT", count, tat);
      for (size_t i = 0; i < dt.size() / 3; ++i) v.tangents[i] += w * glm::dvec4(dt[3 * i], dt[3 * i + 1], dt[3 * i + 2], 0.0);
    }
  }
}

size_t apply_skin(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::vector<glm::dmat4>& joints,
                  VertexArrays& v, const std::string& at) {
  const size_t count = v.positions.size();
  std::vector<glm::dmat4> skin(count, glm::dmat4(0.0));
  std::vector<double> total(count, 0.0);
  for (int set = 0;; ++set) {
    auto j = prim.attributes.find("JOINTS_" + std::to_string(set));
    auto w = prim.attributes.find("WEIGHTS_" + std::to_string(set));
    if (j == prim.attributes.end() || w == prim.attributes.end()) break;
    const std::vector<float> ji = read_float_accessor(model, j->second, 4);
    const std::vector<float> wi = read_float_accessor(model, w->second, 4);
    if (ji.size() != 4 * count || wi.size() != 4 * count)
      fail(ErrorKind::Input, at + ": JOINTS_" + std::to_string(set) + "/WEIGHTS_" + std::to_string(set) +
                                 " and POSITION counts differ");
    for (size_t i = 0; i < count; ++i)
      for (size_t c = 0; c < 4; ++c) {
        const double weight = wi[4 * i + c];
        if (weight == 0.0) continue;
        const size_t joint = size_t(ji[4 * i + c]);
        if (joint >= joints.size())
          fail(ErrorKind::Input, at + ": JOINTS_" + std::to_string(set) + " vertex " + std::to_string(i) + " names joint " +
                                     std::to_string(joint) + ", past the skin's " + std::to_string(joints.size()));
        skin[i] += weight * joints[joint];
        total[i] += weight;
      }
  }
  size_t unusable = 0;
  for (size_t i = 0; i < count; ++i) {
    if (!(total[i] > 0.0) || !std::isfinite(total[i])) {
      ++unusable;
      continue;
    }
    const glm::dmat4 m = skin[i] / total[i];  // weights that do not sum to 1 are normalised
    v.positions[i] = glm::dvec3(m * glm::dvec4(v.positions[i], 1.0));
    const glm::dmat3 linear(m);
    const double det = glm::determinant(linear);
    if (!v.normals.empty()) v.normals[i] = (det < 0.0 ? -1.0 : 1.0) * (cofactor(linear) * v.normals[i]);
    if (!v.tangents.empty()) v.tangents[i] = glm::dvec4(linear * glm::dvec3(v.tangents[i]), v.tangents[i].w);
  }
  return unusable;
}

}  // namespace vkphong
