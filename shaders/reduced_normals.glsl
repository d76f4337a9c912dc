// What both compute passes of reduced-normals share: the resources, the
// G-buffer sample, lighting one pixel with shade() (lighting.glsl, the one copy
// of the model) and writing the outputs the forward models write
// (outputs.glsl's attachments, here as storage images). The lattice and the
// edge test are described in docs/shading-reduced-normals.md.
#extension GL_GOOGLE_include_directive : require
#include "gpu_types.h"

// Set 0: the same buffers the graphics pipelines see (bindings.glsl without its
// per-draw push constants, which a compute pass has no use for).
layout(set = 0, binding = kBindingFrame, std140) uniform FrameBlock { FrameConstants frame; };
layout(set = 0, binding = kBindingLights, std430) readonly buffer LightBlock { Light lights[]; };
layout(set = 0, binding = kBindingMaterials, std430) readonly buffer MaterialBlock { Material materials[]; };
// Per pixel the material varies, so the lights and materials stay in storage buffers here.
Light light_at(uint i) { return lights[i]; }
#include "lighting.glsl"
#include "finite.glsl"

// Set 1: the pass's own (renderer/frame/reduced_normals_pass.cpp binds it).
layout(set = 1, binding = 0, std140) uniform ParamsBlock {
  uvec4 size_step;   // x: width, y: height, z: lattice step s (>= 2)
  vec4 thresholds;   // x: min cos between a neighbour's normal and the pixel's; y: max relative depth gap;
                     // z: max relative colour gap per channel
} params;
layout(set = 1, binding = 1, std430) buffer CounterBlock {
  uint interpolated;  // non-lattice pixels filled from lit neighbours
  uint fallback;      // non-lattice pixels lit themselves (edge test failed)
} counters;
layout(set = 1, binding = 2, rgba32f) uniform readonly image2D g_position;
layout(set = 1, binding = 3, rgba32f) uniform readonly image2D g_normal;
layout(set = 1, binding = 4, rgba32f) uniform readonly image2D g_color;
// The outputs, in shading/attachments.h order (a reduced-normals frame holds
// its beauty in one RGBA attachment, BeautyLayout::Rgba). Read back (lit
// lattice pixels) by the fill pass, hence not writeonly.
layout(set = 1, binding = 5, rgba32f) uniform image2D out_color;
#ifdef VKPHONG_AOV
const int kOutputs = 7;
layout(set = 1, binding = 6, rgba32f) uniform image2D out_normal_depth;
layout(set = 1, binding = 7, rgba32f) uniform image2D out_emission;
layout(set = 1, binding = 8, rgba32f) uniform image2D out_ambient;
layout(set = 1, binding = 9, rgba32f) uniform image2D out_diffuse;
layout(set = 1, binding = 10, rgba32f) uniform image2D out_specular;
layout(set = 1, binding = 11, rgba32f) uniform image2D out_transmitted;
#else
const int kOutputs = 1;
#endif

ivec2 image_size() { return ivec2(params.size_step.xy); }
int lattice_step() { return int(params.size_step.z); }
bool inside(ivec2 p) { return all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, image_size())); }

// Lattice pixels: (x + y) mod s == 0 (s = 2: a checkerboard). The first one
// of row y is at x0 = (s - y mod s) mod s, then every s pixels.
int lattice_x0(int y) { int s = lattice_step(); return (s - y % s) % s; }

struct GSample {
  vec3 P, N, color;
  float depth;
  uint material;
  float surface;  // 0: nothing drawn here
};

GSample load_sample(ivec2 p) {
  vec4 a = imageLoad(g_position, p), b = imageLoad(g_normal, p), c = imageLoad(g_color, p);
  GSample g;
  g.P = a.xyz;
  g.material = uint(a.w);
  g.N = b.xyz;
  g.depth = b.w;
  g.color = c.rgb;
  g.surface = c.w;
  return g;
}

// The beauty (rgb) and the AOV terms of one pixel: what gets interpolated.
struct PixelValue {
  vec3 v[7];  // kAttachments order, [1] (normal/depth) unused: every pixel writes its own
};

void store(ivec2 p, GSample g, PixelValue value) {
  bool covered = g.surface > 0.0;
  float a = covered ? 1.0 : 0.0;  // alpha: coverage, as the forward models' clear/draw
  imageStore(out_color, p, vec4(finite_non_negative(value.v[0]), a));
#ifdef VKPHONG_AOV
  imageStore(out_normal_depth, p, covered ? vec4(g.N, g.depth) : vec4(0.0));
  imageStore(out_emission, p, vec4(finite_non_negative(value.v[2]), a));
  imageStore(out_ambient, p, vec4(finite_non_negative(value.v[3]), a));
  imageStore(out_diffuse, p, vec4(finite_non_negative(value.v[4]), a));
  imageStore(out_specular, p, vec4(finite_non_negative(value.v[5]), a));
  imageStore(out_transmitted, p, vec4(finite_non_negative(value.v[6]), a));
#endif
}

PixelValue zero_value() {
  PixelValue z;
  for (int i = 0; i < 7; ++i) z.v[i] = vec3(0.0);
  return z;
}

// Phong at this pixel: shade() with exactly the fragment shader's inputs.
void light_pixel(ivec2 p, GSample g) {
  PixelValue value = zero_value();
  if (g.surface > 0.0) {
    LightingTerms t = shade(materials[g.material], g.P, g.N, frame.eye, g.color);
    value.v[0] = total(t);
    value.v[2] = t.emission;
    value.v[3] = t.ambient;
    value.v[4] = t.diffuse;
    value.v[5] = t.specular;
    value.v[6] = t.transmitted;
  }
  store(p, g, value);
}

// A lit lattice pixel's stored values (written by the lattice pass).
PixelValue load_value(ivec2 p) {
  PixelValue value = zero_value();
  value.v[0] = imageLoad(out_color, p).rgb;
#ifdef VKPHONG_AOV
  value.v[2] = imageLoad(out_emission, p).rgb;
  value.v[3] = imageLoad(out_ambient, p).rgb;
  value.v[4] = imageLoad(out_diffuse, p).rgb;
  value.v[5] = imageLoad(out_specular, p).rgb;
  value.v[6] = imageLoad(out_transmitted, p).rgb;
#endif
  return value;
}
