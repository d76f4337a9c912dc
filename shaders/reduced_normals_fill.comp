#version 450
// reduced-normals, pass 3: every pixel off the lattice. With r = (x + y) mod s,
// its lattice neighbours along the row are (x - r, y) and (x - r + s, y), along
// the column (x, y - r) and (x, y - r + s); each pair that passes the edge test
// gives the linear interpolation (1 - r/s) a + (r/s) b (s = 2: the mean of the
// two adjacent pixels), and the result is the mean over the pairs that pass
// (s = 2, both: the mean of the four adjacent pixels, the lecture's rule).
// No pair passes (a silhouette, a material edge, a crease): Phong here.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_basic : require
#include "reduced_normals.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

// The edge test for one neighbour: drawn, the same primitive instance and
// material, a normal within the threshold angle of the pixel's, and its
// colour (COLOR_0 x texel) within the relative gap of the pixel's in every
// channel. The colour test keeps texture out of the interpolation: the
// neighbours' lit values carry their own texels, so across a texel edge
// the mean would blur the texture (a magnified checkerboard got grey pixels
// along every texel edge); there the pixel is lit itself instead.
bool same_surface(ivec2 q, GSample c, out GSample g) {
  if (!inside(q)) return false;
  g = load_sample(q);
  bool same_colour = all(lessThanEqual(abs(g.color - c.color), params.thresholds.z * max(g.color, c.color)));
  return g.surface == c.surface && g.material == c.material && dot(g.N, c.N) >= params.thresholds.x && same_colour;
}

// One pair: both ends on the pixel's surface, and the depth interpolated
// between them within the relative gap of the pixel's own (no fold or
// self-occlusion between the ends). Adds its interpolation to `sum`.
bool add_pair(ivec2 a, ivec2 b, float t, GSample c, inout PixelValue sum) {
  GSample ga, gb;
  if (!same_surface(a, c, ga) || !same_surface(b, c, gb)) return false;
  if (abs(mix(ga.depth, gb.depth, t) - c.depth) > params.thresholds.y * abs(c.depth)) return false;
  PixelValue va = load_value(a), vb = load_value(b);
  for (int i = 0; i < 7; ++i) sum.v[i] += va.v[i] * (1.0 - t) + vb.v[i] * t;
  return true;
}

void main() {
  // Invocation (j, y): the row's off-lattice pixels, s - 1 between lattice
  // pixels, starting one lattice period before x0 (the pixels left of it).
  const int s = lattice_step();
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  int k = id.x / (s - 1) - 1, r = 1 + id.x % (s - 1);
  ivec2 p = ivec2(lattice_x0(id.y) + k * s + r, id.y);
  uint interpolated = 0u, fallback = 0u;
  if (inside(p)) {
    GSample c = load_sample(p);
    if (c.surface <= 0.0) {
      store(p, c, zero_value());
    } else {
      const float t = float(r) / float(s);
      PixelValue sum = zero_value();
      int pairs = int(add_pair(p - ivec2(r, 0), p + ivec2(s - r, 0), t, c, sum)) +
                  int(add_pair(p - ivec2(0, r), p + ivec2(0, s - r), t, c, sum));
      if (pairs == 0) {
        light_pixel(p, c);
        fallback = 1u;
      } else {
        const float w = 1.0 / float(pairs);
        for (int i = 0; i < 7; ++i) sum.v[i] *= w;
        store(p, c, sum);
        interpolated = 1u;
      }
    }
  }
  // One global atomic per subgroup instead of one per pixel; no barrier (on
  // llvmpipe a barrier switches every invocation's coroutine: measured slower).
  interpolated = subgroupAdd(interpolated);
  fallback = subgroupAdd(fallback);
  if (subgroupElect()) {
    if (interpolated > 0u) atomicAdd(counters.interpolated, interpolated);
    if (fallback > 0u) atomicAdd(counters.fallback, fallback);
  }
}
