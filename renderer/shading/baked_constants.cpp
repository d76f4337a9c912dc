#include "shading/baked_constants.h"

#include <algorithm>
#include <cstring>

namespace vkphong {
namespace {

// Appends the dwords of a vec4 or uvec4, bit for bit.
template <class V>
void append(std::vector<uint32_t>& out, const V& v) {
  static_assert(sizeof(V) == 4 * sizeof(uint32_t));
  uint32_t w[4];
  std::memcpy(w, &v, sizeof w);
  out.insert(out.end(), w, w + 4);
}

}  // namespace

std::vector<uint32_t> baked_values(const gpu::FrameConstants& frame, const gpu::Material& material,
                                   const std::vector<gpu::Light>& lights) {
  std::vector<uint32_t> v;
  append(v, frame.eye);
  append(v, frame.ambient);
  append(v, frame.options);
  for (const auto* field : {&material.ambient, &material.diffuse, &material.specular, &material.emission,
                            &material.transmission, &material.refraction})
    append(v, *field);
  append(v, material.flags);
  for (uint32_t i = 0; i < gpu::kBakedLights; ++i) {
    const gpu::Light l = i < lights.size() ? lights[i] : gpu::Light{};
    for (const auto* field : {&l.position, &l.direction, &l.intensity, &l.attenuation, &l.cone}) append(v, *field);
    append(v, l.kind);
  }
  return v;
}

}  // namespace vkphong
