// Flat shading's provoking-vertex layout (scene/provoking_layout.h): every
// triangle provoked by a vertex of its own, the mesh and its windings kept,
// and few copies (closed meshes: one vertex per triangle).
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "bench/procedural.h"
#include "scene/provoking_layout.h"

namespace vkphong::test {
namespace {

// What every layout must be: the same triangles in the same order, each a
// cyclic rotation of its own (winding kept), each first vertex carrying that
// triangle, no vertex first of two.
void expect_valid(const std::vector<uint32_t>& indices, uint32_t vertex_count, const ProvokingLayout& l) {
  ASSERT_EQ(l.indices.size(), indices.size());
  ASSERT_EQ(l.source_vertex.size(), l.triangle.size());
  std::vector<int> first_of(l.source_vertex.size(), 0);
  for (size_t t = 0; t < indices.size() / 3; ++t) {
    SCOPED_TRACE(t);
    uint32_t src[3];
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(l.indices[3 * t + k], l.source_vertex.size());
      src[k] = l.source_vertex[l.indices[3 * t + k]];
      ASSERT_LT(src[k], vertex_count);
    }
    const uint32_t* in = &indices[3 * t];
    const bool rotation = (src[0] == in[0] && src[1] == in[1] && src[2] == in[2]) ||
                          (src[0] == in[1] && src[1] == in[2] && src[2] == in[0]) ||
                          (src[0] == in[2] && src[1] == in[0] && src[2] == in[1]);
    EXPECT_TRUE(rotation) << in[0] << " " << in[1] << " " << in[2];
    EXPECT_EQ(l.triangle[l.indices[3 * t]], t);
    ++first_of[l.indices[3 * t]];
  }
  for (size_t v = 0; v < first_of.size(); ++v) EXPECT_LE(first_of[v], 1) << v;
  // A vertex's triangle uses it (so even one that provokes nothing is lit with finite, real values).
  for (size_t v = 0; v < l.triangle.size(); ++v) {
    const uint32_t* tri = &indices[3 * size_t(l.triangle[v])];
    EXPECT_TRUE(std::count(tri, tri + 3, l.source_vertex[v]) > 0) << v;
  }
}

TEST(ProvokingLayout, ClosedMeshesNeedOneVertexPerTriangle) {
  for (bench::Shape shape : {bench::Shape::Sphere, bench::Shape::Torus}) {
    for (size_t triangles : {size_t(200), size_t(5000)}) {
      const Scene scene = bench::make_procedural_scene({shape, triangles, 1, 0});
      const Primitive& p = scene.primitives.at(0);
      const ProvokingLayout l = provoking_layout(p.indices, uint32_t(p.positions.size()));
      SCOPED_TRACE(triangles);
      expect_valid(p.indices, uint32_t(p.positions.size()), l);
      // At least one vertex per triangle is needed; the greedy choice needs no more.
      EXPECT_EQ(l.source_vertex.size(), p.triangle_count());
    }
  }
}

TEST(ProvokingLayout, CopiesOnlyWhereEveryVertexIsTaken) {
  // A fan of 4 triangles around vertex 0 (vertices 0..5): 6 vertices, no copy.
  const std::vector<uint32_t> fan = {0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5};
  ProvokingLayout l = provoking_layout(fan, 6);
  expect_valid(fan, 6, l);
  EXPECT_EQ(l.source_vertex.size(), 6u);  // 4 triangles provoked by 4 of the 6 vertices
  // One triangle four times (rotated): three provoked by its three vertices, the fourth by a copy.
  const std::vector<uint32_t> same = {0, 1, 2, 0, 1, 2, 1, 2, 0, 2, 0, 1};
  l = provoking_layout(same, 3);
  expect_valid(same, 3, l);
  EXPECT_EQ(l.source_vertex.size(), 4u);
  // A degenerate triangle (a vertex repeated) is kept as it is.
  const std::vector<uint32_t> degenerate = {0, 0, 1};
  l = provoking_layout(degenerate, 2);
  expect_valid(degenerate, 2, l);
  // Nothing to lay out.
  l = provoking_layout({}, 0);
  EXPECT_TRUE(l.indices.empty());
  EXPECT_TRUE(l.source_vertex.empty());
}

}  // namespace
}  // namespace vkphong::test
