// The exact counts of one submitted frame (pipeline statistics, reduced-normals'
// pixels): what PreparedFrame::draw measures and the bench reports per run, one
// struct so neither copies the other field by field.
#pragma once

#include <cstdint>

namespace vkphong {

struct FrameCounts {
  bool has_statistics = false;
  uint64_t input_vertices = 0, input_primitives = 0, vs_invocations = 0, gs_invocations = 0, gs_primitives = 0;
  uint64_t clipping_invocations = 0, clipping_primitives = 0, fs_invocations = 0;
  uint64_t cs_invocations = 0;  // reduced-normals' lighting passes
  // reduced-normals: covered off-lattice pixels filled from neighbours / lit themselves (edge test failed).
  uint64_t reduced_interpolated = 0, reduced_fallback = 0;
};

}  // namespace vkphong
