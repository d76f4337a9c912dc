#version 450
// reduced-normals, pass 2: light the lattice pixels ((x + y) mod s == 0) with
// shade(), exactly as Phong's fragment shader would; clear the uncovered ones.
// One invocation per lattice pixel: (i, y) -> x = x0(y) + i s.
#extension GL_GOOGLE_include_directive : require
#include "reduced_normals.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  ivec2 p = ivec2(lattice_x0(id.y) + id.x * lattice_step(), id.y);
  if (!inside(p)) return;
  light_pixel(p, load_sample(p));
}
