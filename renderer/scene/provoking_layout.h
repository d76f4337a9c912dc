// Flat shading without a geometry shader: a triangle's flat outputs are its
// first (provoking) vertex's, so if no vertex is the first of two triangles,
// each vertex can carry one triangle's values and the vertex shader lights
// each triangle once (flat.vert). This rearranges an indexed triangle list
// into such a layout while keeping the vertices shared: a vertex is copied
// only where all three of a triangle's vertices already provoke another one
// (about T - V copies on a closed mesh, which has T ~ 2V triangles, against 3T
// vertices for a mesh unshared per triangle).
#pragma once

#include <cstdint>
#include <vector>

namespace vkphong {

struct ProvokingLayout {
  // Three per triangle, in the input's triangle order, each triangle's
  // vertices a cyclic rotation of its own (the winding is kept); indexes the
  // new vertices below.
  std::vector<uint32_t> indices;
  // Per new vertex: the input vertex it copies (its position), and the
  // triangle whose values it carries: the one it is the first vertex of, or,
  // for a vertex that is first of none, the first triangle that uses it (its
  // values are then lit but never seen).
  std::vector<uint32_t> source_vertex;
  std::vector<uint32_t> triangle;
};

// `indices`: 3 per triangle, each < vertex_count. New vertices are numbered
// in the order the new index list first uses them (the vertex cache's order).
ProvokingLayout provoking_layout(const std::vector<uint32_t>& indices, uint32_t vertex_count);

}  // namespace vkphong
