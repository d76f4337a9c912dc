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

// Interpolating values near the largest float (a saturated HDR vertex colour)
// can round past it: clamp what reaches the attachment once more.
vec3 finite_non_negative(vec3 c) {
  c = mix(c, vec3(0.0), isnan(c));
  return clamp(c, vec3(0.0), vec3(3.402823466e38));
}

void write_outputs(vec3 beauty, vec3 emission, vec3 ambient, vec3 diffuse, vec3 specular, vec3 transmitted,
                   vec3 normal, float depth) {
  out_color = vec4(finite_non_negative(beauty), 1.0);
#ifdef VKPHONG_AOV
  out_normal_depth = vec4(normal, depth);
  out_emission = vec4(finite_non_negative(emission), 1.0);
  out_ambient = vec4(finite_non_negative(ambient), 1.0);
  out_diffuse = vec4(finite_non_negative(diffuse), 1.0);
  out_specular = vec4(finite_non_negative(specular), 1.0);
  out_transmitted = vec4(finite_non_negative(transmitted), 1.0);
#endif
}
