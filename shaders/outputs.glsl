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

void write_outputs(vec3 beauty, vec3 emission, vec3 ambient, vec3 diffuse, vec3 specular, vec3 transmitted,
                   vec3 normal, float depth) {
  out_color = vec4(beauty, 1.0);
#ifdef VKPHONG_AOV
  out_normal_depth = vec4(normal, depth);
  out_emission = vec4(emission, 1.0);
  out_ambient = vec4(ambient, 1.0);
  out_diffuse = vec4(diffuse, 1.0);
  out_specular = vec4(specular, 1.0);
  out_transmitted = vec4(transmitted, 1.0);
#endif
}
