// The one guard against non-finite values, applied where a value leaves a
// shader (outputs.glsl's attachments, reduced_normals.glsl's images) rather
// than per lighting term: a NaN becomes 0, an Inf or a value past the float
// range the largest float, a negative value 0. Intermediate values may
// overflow (fp16 above 65504, an HDR light, interpolating near the largest
// float); what reaches the image never does.
#ifndef VKPHONG_FINITE_GLSL
#define VKPHONG_FINITE_GLSL
vec3 finite_non_negative(vec3 c) {
  c = mix(c, vec3(0.0), isnan(c));
  return clamp(c, vec3(0.0), vec3(3.402823466e38));
}
#endif
