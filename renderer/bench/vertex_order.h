// The order the bench draws a mesh's triangles and stores its vertices in,
// for lavapipe's vertex cache. lavapipe's draw module splits an indexed draw
// into segments of 1023 indices and shades each vertex of a segment once per
// slot of a 256-entry cache indexed by the vertex index modulo 256, emptied at
// every segment: a mesh stored in an arbitrary order re-shades its vertices
// (glmark2's bunny: 130,705 vertex invocations for 34,835 vertices). Triangles
// in meshoptimizer's FIFO vertex-cache order and vertices renumbered in the
// order those triangles first use them (so that a segment's indices are near
// each other and rarely share a slot) shade each vertex ~1.2 times. It is what
// an offline mesh optimiser (e.g. gltfpack) would store; a render does not pay
// for it on one frame.
//
// The image is the same but where two triangles tie in depth at a pixel centre
// (the one drawn first wins): each triangle keeps its corners in order, and a
// vertex its attributes. BLEND primitives keep their order (it is their
// blending order), as do points and lines.
#pragma once

#include "scene/scene.h"

namespace vkphong::bench {

// False (nothing changed) in a build without meshoptimizer.
bool vertex_cache_order_available();
// Reorders the scene's opaque and MASK triangle primitives (and renumbers
// their vertices, but not a skinned primitive's, whose skin keeps vertex order).
void reorder_for_vertex_cache(Scene& scene);

}  // namespace vkphong::bench
