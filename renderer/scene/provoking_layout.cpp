#include "scene/provoking_layout.h"

#include <cstddef>
#include <limits>

namespace vkphong {

// Over 60 lines on purpose: its three passes (choose each triangle's provoking
// vertex, place the vertices, write the rotated indices) share the per-vertex
// and per-triangle arrays they fill in turn; split, each would take them all.
ProvokingLayout provoking_layout(const std::vector<uint32_t>& indices, uint32_t vertex_count) {
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  const size_t triangles = indices.size() / 3;
  // How many of the triangles not yet placed use each vertex.
  std::vector<uint32_t> remaining(vertex_count, 0);
  for (size_t i = 0; i < 3 * triangles; ++i) ++remaining[indices[i]];

  // Pass 1: which vertex provokes each triangle. Greedy in triangle order: of
  // a triangle's vertices that provoke nothing yet, the one with the fewest
  // triangles left to claim it later (so few vertices end up provoking none);
  // ties keep the file's first vertex. None free: the triangle gets a copy.
  std::vector<uint32_t> provokes(vertex_count, kNone);
  std::vector<uint8_t> rotation(triangles, 0);
  std::vector<bool> copied(triangles, false);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t* tri = &indices[3 * t];
    int best = -1;
    for (int k = 0; k < 3; ++k)
      if (provokes[tri[k]] == kNone && (best < 0 || remaining[tri[k]] < remaining[tri[best]])) best = k;
    for (int k = 0; k < 3; ++k) --remaining[tri[k]];
    if (best < 0) {
      copied[t] = true;
    } else {
      rotation[t] = uint8_t(best);
      provokes[tri[best]] = uint32_t(t);
    }
  }

  // Pass 2: number the vertices in the order the rotated triangles use them.
  // A triangle's other two vertices need only the position, so they may refer
  // to any copy of it: the one used last, or a copy that a triangle a few
  // places on will be provoked by, made now. Either is likely still in the
  // vertex cache when used again (lavapipe shades a vertex again once its
  // index has left the cache: made at its provoking triangle instead, a grid's
  // copies cost a second invocation each, 1.5 per triangle instead of 1.0).
  constexpr size_t kCopyAhead = 32;  // triangles: well within any vertex cache's reach
  // The copied triangles by their first vertex, in order: next_copy[t] follows t.
  std::vector<uint32_t> first_copy(vertex_count, kNone), next_copy(triangles, kNone), copy_id(triangles, kNone);
  for (size_t t = triangles; t-- > 0;)
    if (copied[t]) {
      next_copy[t] = first_copy[indices[3 * t]];
      first_copy[indices[3 * t]] = uint32_t(t);
    }
  ProvokingLayout out;
  out.indices.reserve(3 * triangles);
  std::vector<uint32_t> original(vertex_count, kNone), latest(vertex_count, kNone);
  auto add = [&](uint32_t source, uint32_t triangle) {
    out.source_vertex.push_back(source);
    out.triangle.push_back(triangle);
    return uint32_t(out.source_vertex.size() - 1);
  };
  auto original_of = [&](uint32_t v, size_t t) {
    if (original[v] == kNone) original[v] = add(v, provokes[v] != kNone ? provokes[v] : uint32_t(t));
    return original[v];
  };
  for (size_t t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = indices[3 * t + (rotation[t] + k) % 3];
      uint32_t id;
      if (k == 0 && copied[t]) {
        id = copy_id[t] != kNone ? copy_id[t] : add(v, uint32_t(t));
        if (first_copy[v] == t) first_copy[v] = next_copy[t];
      } else if (k == 0) {
        id = original_of(v, t);  // the original provokes t
      } else if (const uint32_t c = first_copy[v]; c != kNone && c > t && c - t <= kCopyAhead) {
        id = copy_id[c] = add(v, c);
        first_copy[v] = next_copy[c];
      } else {
        id = latest[v] != kNone ? latest[v] : original_of(v, t);
      }
      latest[v] = id;
      out.indices.push_back(id);
    }
  }
  return out;
}

}  // namespace vkphong
