#include "bench/skinning_cost.h"

#include <cstdio>
#include <memory>

#include "frame/gpu_skin.h"

namespace vkphong::bench {

std::optional<SkinningCost> measure_skinning_cost(FrameRenderer& renderer, const Scene& scene, const RenderSettings& settings,
                                                  const std::string& label, int frames, int warmup) {
  if (!has_skinned_primitive(scene)) return std::nullopt;
  SkinningCost c;
  c.scene = label;
  c.shading = settings.shading ? to_string(*settings.shading) : "per material";
  c.width = settings.width;
  c.height = settings.height;
  Scene host_skinned = scene;  // the same vertices, already posed on the host
  for (Primitive& p : host_skinned.primitives) {
    if (p.skin) c.skinned_vertices += p.positions.size();
    p.skin.reset();
  }
  host_skinned.joint_matrices.clear();
  std::unique_ptr<PreparedFrame> skinned = renderer.prepare(scene, settings);
  std::unique_ptr<PreparedFrame> unskinned = renderer.prepare(host_skinned, settings);
  for (int i = 0; i < warmup; ++i) {
    skinned->draw();
    unskinned->draw();
  }
  std::vector<double> with, without;
  for (int i = 0; i < frames; ++i) {
    const FrameStats s = skinned->draw();
    with.push_back(s.gpu_ms);
    c.vs_invocations = s.vs_invocations;
    without.push_back(unskinned->draw().gpu_ms);
  }
  c.skinned_ms = summarize(with);
  c.unskinned_ms = summarize(without);
  if (c.vs_invocations) c.ns_per_vertex = (c.skinned_ms.median - c.unskinned_ms.median) * 1e6 / double(c.vs_invocations);
  return c;
}

std::string describe(const SkinningCost& c) {
  char line[320];
  std::snprintf(line, sizeof line,
                "%s %s %dx%d: skinning on the GPU %.3f ms against %.3f ms with the host's skinned vertices "
                "(median GPU times), %llu vertex invocations: %.1f ns per vertex (%zu skinned vertices)",
                c.scene.c_str(), c.shading.c_str(), c.width, c.height, c.skinned_ms.median, c.unskinned_ms.median,
                static_cast<unsigned long long>(c.vs_invocations), c.ns_per_vertex, c.skinned_vertices);
  return line;
}

}  // namespace vkphong::bench
