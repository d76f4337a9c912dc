// The fragment outputs: the beauty image, in four single-channel planes (R, G,
// B, A: llvmpipe stores them far cheaper than one RGBA32F pixel), or where
// alpha is coverage the R plane and a G, B pair at location 1 (out_g's first
// two components; out_b then meets no attachment); in the --aov
// builds (VKPHONG_AOV) as one RGBA attachment followed by the normal, the depth
// and each term in its own. Attachment order is renderer/shading/attachments.h.
// A plane keeps its output's first component; the fourth is the alpha its
// BLEND state reads. Where the frame has no A plane (alpha is coverage) out_a
// meets no attachment and is dropped.
#ifndef VKPHONG_AOV
layout(location = 0) out vec4 out_r;
layout(location = 1) out vec4 out_g;
layout(location = 2) out vec4 out_b;
layout(location = 3) out vec4 out_a;
#else
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_normal_depth;  // xyz: the shaded normal; w: distance along the view axis
layout(location = 2) out vec4 out_emission;
layout(location = 3) out vec4 out_ambient;
layout(location = 4) out vec4 out_diffuse;
layout(location = 5) out vec4 out_specular;
layout(location = 6) out vec4 out_transmitted;
#endif

// The beauty's alpha (and the term layers', so that BLEND materials blend
// every layer alike); set before write_outputs, 1 unless alpha modes apply.
float g_alpha = 1.0;

#include "finite.glsl"

void write_outputs(vec3 beauty, vec3 emission, vec3 ambient, vec3 diffuse, vec3 specular, vec3 transmitted,
                   vec3 normal, float depth) {
#ifndef VKPHONG_AOV
  const vec3 c = finite_non_negative(beauty);
  // The sign bit cleared (a +0 where the guard left -0): a frame without an A
  // plane reads a drawn pixel from it (renderer/shading/attachments.h).
  out_r = vec4(uintBitsToFloat(floatBitsToUint(c.r) & 0x7fffffffu), 0.0, 0.0, g_alpha);
  out_g = vec4(c.g, c.b, 0.0, g_alpha);
  out_b = vec4(c.b, 0.0, 0.0, g_alpha);
  // g_alpha is 1 but in BLEND draws, where the plane blends 1 x src alpha +
  // dst x (1 - src alpha): the RGBA attachment's alpha, (1, 1 - src alpha), exactly.
  out_a = vec4(1.0, 0.0, 0.0, g_alpha);
#else
  out_color = vec4(finite_non_negative(beauty), g_alpha);
  out_normal_depth = vec4(normal, depth);
  out_emission = vec4(finite_non_negative(emission), g_alpha);
  out_ambient = vec4(finite_non_negative(ambient), g_alpha);
  out_diffuse = vec4(finite_non_negative(diffuse), g_alpha);
  out_specular = vec4(finite_non_negative(specular), g_alpha);
  out_transmitted = vec4(finite_non_negative(transmitted), g_alpha);
#endif
}
