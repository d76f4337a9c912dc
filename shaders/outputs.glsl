// The fragment outputs: the beauty image, and in the --aov builds
// (VKPHONG_AOV) the normal, the depth and each term in its own attachment.
// Attachment order is kAttachments in renderer/shading/attachments.h.
layout(location = 0) out vec4 out_color;
#ifdef VKPHONG_AOV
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
  out_color = vec4(finite_non_negative(beauty), g_alpha);
#ifdef VKPHONG_AOV
  out_normal_depth = vec4(normal, depth);
  out_emission = vec4(finite_non_negative(emission), g_alpha);
  out_ambient = vec4(finite_non_negative(ambient), g_alpha);
  out_diffuse = vec4(finite_non_negative(diffuse), g_alpha);
  out_specular = vec4(finite_non_negative(specular), g_alpha);
  out_transmitted = vec4(finite_non_negative(transmitted), g_alpha);
#endif
}
