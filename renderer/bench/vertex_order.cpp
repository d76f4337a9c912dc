#include "bench/vertex_order.h"

#include <cstdint>
#include <vector>

#ifdef VKPHONG_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

namespace vkphong::bench {
namespace {

#ifdef VKPHONG_HAVE_MESHOPTIMIZER
// meshoptimizer's FIFO optimiser's cache size: on glmark2's models 32 (with the
// renumbering) needs the fewest invocations of lavapipe's cache (cat 8,801,
// asteroid-high 29,075, bunny 42,518; its LRU optimiser 8,947 / 29,469 / 43,082).
constexpr unsigned kFifoCacheSize = 32;

// `values` permuted to the new vertex numbers (`remap`: old -> new, ~0u for an
// unused vertex, which is dropped); an empty (absent) attribute stays empty.
template <typename T>
void renumber(std::vector<T>& values, const std::vector<unsigned>& remap, size_t used) {
  if (values.empty()) return;
  std::vector<T> out(used);
  for (size_t v = 0; v < remap.size(); ++v)
    if (remap[v] != ~0u) out[remap[v]] = values[v];
  values.swap(out);
}

void reorder_primitive(Primitive& p) {
  const size_t vertices = p.positions.size();
  const std::vector<uint32_t> file_order = p.indices;
  meshopt_optimizeVertexCacheFifo(p.indices.data(), file_order.data(), file_order.size(), vertices, kFifoCacheSize);
  if (p.skin) return;  // the skin's arrays are per vertex, in the file's order
  std::vector<unsigned> remap(vertices);
  const size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), p.indices.data(), p.indices.size(), vertices);
  for (uint32_t& i : p.indices) i = remap[i];
  renumber(p.positions, remap, used);
  renumber(p.normals, remap, used);
  renumber(p.colors, remap, used);
  for (auto& t : p.texcoords) renumber(t, remap, used);
  renumber(p.tangents, remap, used);
}
#endif

}  // namespace

bool vertex_cache_order_available() {
#ifdef VKPHONG_HAVE_MESHOPTIMIZER
  return true;
#else
  return false;
#endif
}

void reorder_for_vertex_cache(Scene& scene) {
#ifdef VKPHONG_HAVE_MESHOPTIMIZER
  for (Primitive& p : scene.primitives)
    if (p.topology == Topology::Triangles && scene.materials[p.material].alpha_mode != AlphaMode::Blend &&
        !p.indices.empty())
      reorder_primitive(p);
#else
  (void)scene;
#endif
}

}  // namespace vkphong::bench
