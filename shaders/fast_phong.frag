#version 450
// fast-phong: the lit colour as a quadratic polynomial across the triangle in
// screen space, through the six values fast_phong.geom computed; nothing of
// the lighting model runs per fragment.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "texturing.glsl"
#include "outputs.glsl"
#define FAST_PHONG_VARYING in
#include "fast_phong_interface.glsl"

// The quadratic Lagrange basis on a triangle in barycentrics b (sum 1), in the
// geometry shader's sample order: vertices b_i (2 b_i - 1), edge midpoints
// 4 b_i b_j. The weights sum to 1; they are scaled by 2^-8 (exact) so that six
// values near the largest float cannot overflow the sum (the caller undoes it).
void quadratic_weights(vec3 b, out float wt[6]) {
  const float kScale = 1.0 / 256.0;
  wt[0] = kScale * b.x * (2.0 * b.x - 1.0);
  wt[1] = kScale * b.y * (2.0 * b.y - 1.0);
  wt[2] = kScale * b.z * (2.0 * b.z - 1.0);
  wt[3] = kScale * 4.0 * b.x * b.y;
  wt[4] = kScale * 4.0 * b.y * b.z;
  wt[5] = kScale * 4.0 * b.z * b.x;
}

// The polynomial at this fragment. A quadratic through non-negative values
// can dip below zero between them (by at most 1/8 of the largest vertex value
// in the worst case): it is clamped to >= 0 here, per term, so that the AOV
// layers still sum to the beauty; and kept finite.
vec3 evaluate(vec3 v[6], float wt[6]) {
  vec3 sum = vec3(0.0);
  for (int k = 0; k < 6; ++k) sum += wt[k] * v[k];
  return finite_non_negative(sum * 256.0);
}

void main() {
  Material m = material;
  TexCoord c = tex_coord(vec4(fp_object_bary_uv.zw, fp_uv1));
  vec4 texel = base_texel(m, c);
  g_alpha = fragment_alpha(m, m.diffuse.w * texel.a * fp_alpha_depth.x);
  vec2 b2 = fp_mode.x > 0.5 ? fp_screen_bary : fp_object_bary_uv.xy;
  // Interpolation can land a hair outside the triangle at its edges (b_i ~ -1e-3
  // at a few pixels of 12-pixel triangles). Into the triangle, keeping the sum 1
  // (clamping alone made it 1.001 there: 0.1% brighter pixels along edges).
  vec3 b = max(vec3(b2, 1.0 - b2.x - b2.y), 0.0);
  b /= b.x + b.y + b.z;  // >= 1: clamping only raised negative coordinates
  float wt[6];
  quadratic_weights(b, wt);
  vec3 emission = finite_non_negative(m.emission.rgb) * emissive_texel(m, c);
  vec3 tint = has_texture(m) ? texel.rgb : vec3(1.0);
#ifdef VKPHONG_AOV
  vec3 ambient = tint * evaluate(fp_a, wt), diffuse = tint * evaluate(fp_b, wt);
  vec3 specular = evaluate(fp_c, wt), transmitted = evaluate(fp_d, wt);
  vec3 beauty = emission + ambient + diffuse + specular + transmitted;
  vec3 N = fp_normal;  // as phong.frag
  if (!kNormalFallback || normalisable(N)) N /= length(N);
  else N = face_normal(gl_PrimitiveID);
  N *= fp_mode.y;
  write_outputs(beauty, emission, ambient, diffuse, specular, transmitted, N, fp_alpha_depth.y);
#else
  vec3 beauty = emission + tint * evaluate(fp_a, wt) + evaluate(fp_b, wt);
  write_outputs(beauty, vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), 0.0);
#endif
}
