#include "scene/gltf_skin_binding.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "scene/gltf_accessors.h"
#include "scene/normals.h"

namespace vkphong {
namespace {

using Influence = std::pair<float, uint32_t>;  // weight, joint (into the skin)

// Every vertex's non-zero, finite influences over all JOINTS_n/WEIGHTS_n sets
// (apply_skin has already refused a joint past the skin's with a weight).
std::vector<std::vector<Influence>> read_influences(const tinygltf::Model& model, const tinygltf::Primitive& src,
                                                    size_t count) {
  std::vector<std::vector<Influence>> out(count);
  for (int set = 0;; ++set) {
    auto j = src.attributes.find("JOINTS_" + std::to_string(set));
    auto w = src.attributes.find("WEIGHTS_" + std::to_string(set));
    if (j == src.attributes.end() || w == src.attributes.end()) break;
    const std::vector<float> ji = read_float_accessor(model, j->second, 4);
    const std::vector<float> wi = read_float_accessor(model, w->second, 4);
    for (size_t i = 0; i < count && 4 * i + 3 < ji.size() && 4 * i + 3 < wi.size(); ++i)
      for (size_t c = 0; c < 4; ++c)
        if (wi[4 * i + c] != 0.0f && std::isfinite(wi[4 * i + c]))
          out[i].push_back({wi[4 * i + c], uint32_t(ji[4 * i + c])});
  }
  return out;
}

// The bind normals and tangents the way the loader made the placed ones:
// the file's (repaired), or generated from the bind positions.
void bind_normals_and_tangents(const VertexArrays& bind, bool mirrored, int tangent_set, const Primitive& placed,
                               Primitive& b) {
  b.indices = placed.indices;
  b.topology = placed.topology;
  b.texcoords[0] = placed.texcoords[0];
  b.texcoords[1] = placed.texcoords[1];
  const bool usable_file_normals = bind.normals.size() == b.positions.size() && !placed.generated_normals;
  if (usable_file_normals)
    for (const glm::dvec3& n : bind.normals) b.normals.push_back(glm::vec3(n));
  if (placed.topology != Topology::Triangles) {
    // Points and lines: lit by the file's normals only where the placed ones are (else unlit, +Z).
    if (b.normals.size() != placed.normals.size()) b.normals = placed.normals;
    for (glm::vec3& n : b.normals) n = glm::length(n) > 1e-20f ? glm::normalize(n) : glm::vec3(0, 0, 1);
  } else if (b.normals.empty()) {
    generate_vertex_normals(b);
  } else {
    repair_vertex_normals(b);
  }
  if (placed.tangents.empty()) return;
  if (bind.tangents.size() == b.positions.size()) {  // the file's TANGENT, handedness as place_vertices sets it
    for (const glm::dvec4& t : bind.tangents) {
      const glm::vec3 d(t);
      const float w = (t.w < 0.0 ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f);
      b.tangents.emplace_back(std::isfinite(d.x + d.y + d.z) ? d : glm::vec3(0.0f), w);
    }
  } else {
    generate_vertex_tangents(b, tangent_set);  // as the loader generated the placed ones
  }
}

}  // namespace

std::shared_ptr<const SkinBinding> skin_binding(const tinygltf::Model& model, const tinygltf::Primitive& src,
                                                const VertexArrays& bind, const MeshDeform& deform, bool mirrored,
                                                int tangent_set, const Primitive& placed, const std::string& at,
                                                std::vector<std::string>& warnings) {
  const size_t count = bind.positions.size();
  Primitive b;
  for (const glm::dvec3& p : bind.positions) b.positions.push_back(glm::vec3(p));
  bind_normals_and_tangents(bind, mirrored, tangent_set, placed, b);
  auto skin = std::make_shared<SkinBinding>();
  skin->positions = std::move(b.positions);
  skin->normals = std::move(b.normals);
  skin->tangents = std::move(b.tangents);
  for (int s = 0; s < 2; ++s) {
    skin->joints[s].assign(count, glm::uvec4(0u));
    skin->weights[s].assign(count, glm::vec4(0.0f));
  }
  const std::vector<std::vector<Influence>> influences = read_influences(model, src, count);
  size_t truncated = 0;
  const size_t joints = deform.joints ? deform.joints->size() : 0;
  for (size_t i = 0; i < count; ++i) {
    std::vector<Influence> in = influences[i];
    in.erase(std::remove_if(in.begin(), in.end(), [&](const Influence& x) { return x.second >= joints; }), in.end());
    if (in.size() > size_t(kMaxSkinInfluences)) {
      std::partial_sort(in.begin(), in.begin() + kMaxSkinInfluences, in.end(),
                        [](const Influence& x, const Influence& y) { return x.first > y.first; });
      in.resize(kMaxSkinInfluences);
      ++truncated;
    }
    double total = 0.0;
    for (const Influence& x : in) total += x.first;
    if (!(total > 0.0) || !std::isfinite(total)) {  // no usable weights: joint 0, the identity (as apply_skin leaves it)
      skin->weights[0][i].x = 1.0f;
      continue;
    }
    for (size_t k = 0; k < in.size(); ++k) {
      skin->joints[k / 4][i][int(k % 4)] = deform.joint_base + in[k].second;
      skin->weights[k / 4][i][int(k % 4)] = float(in[k].first / total);  // normalised to sum 1
    }
  }
  if (truncated)
    warnings.push_back(at + ": " + std::to_string(truncated) + " vertex(es) with more than " +
                       std::to_string(kMaxSkinInfluences) + " joint weights skinned by their " +
                       std::to_string(kMaxSkinInfluences) + " largest (renormalised)");
  return skin;
}

}  // namespace vkphong
