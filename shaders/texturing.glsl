// The material maps per fragment, and alpha (docs/scene-format.md, "Material
// maps"). Every map a fragment reads goes through sample_map(), the one place
// a fragment samples a texture, so a change to how textures are sampled
// applies to every map. Needs bindings.glsl and specialization.glsl.
#include "maps.glsl"

// Texture coordinates with their screen-space derivatives, which select the
// mip level: xy TEXCOORD_0, zw TEXCOORD_1. Take them with tex_coord() at the
// top of main(), in uniform control flow and before any discard, from the
// interpolated varying itself: every invocation of the 2x2 quad then holds a
// valid value. Why not texture() on the transformed coordinates: the
// KHR_texture_transform rows are material data, and lavapipe loaded the
// materials (then a storage buffer) only for the quad's covered pixels (its
// helper pixels read 0; this rule does not depend on how a buffer is bound),
// so at every quad a triangle edge crosses the implicit derivatives of
// uv' = M uv + t mixed (0, 0) with real coordinates: a level of detail up to
// the 1x1 level, i.e. lines in the texture's mean colour along every edge
// (issue 12). The varying's own derivatives are right in all four pixels; the
// transform is applied to them analytically in sample_map() (d(M uv + t) = M du).
struct TexCoord {
  vec4 uv, dx, dy;  // the coordinates and their derivatives along screen x and y
};
TexCoord tex_coord(vec4 uv) { return TexCoord(uv, dFdx(uv), dFdy(uv)); }
// Coordinates constant over the primitive (flat shading's one texel per
// triangle): zero derivatives, so the base level is read with the
// magnification filter, exactly one texel value per triangle.
TexCoord constant_tex_coord(vec4 uv) { return TexCoord(uv, vec4(0.0), vec4(0.0)); }

// The one texture lookup of every fragment shader: the map in `slot` at its
// TEXCOORD set through its KHR_texture_transform (rows uv_rows[2 slot],
// [2 slot + 1]), with the level of detail from c's derivatives. It may be
// called anywhere, also after a discard or in a branch.
vec4 sample_map(sampler2D map, Material m, uint slot, TexCoord c) {
  bool second = (m.maps.y & (1u << slot)) != 0u;
  vec2 st = second ? c.uv.zw : c.uv.xy;
  vec2 dx = second ? c.dx.zw : c.dx.xy;
  vec2 dy = second ? c.dy.zw : c.dy.xy;
  vec4 row0 = m.uv_rows[2u * slot], row1 = m.uv_rows[2u * slot + 1u];
  vec3 p = vec3(st, 1.0);
  mat2 linear = mat2(row0.x, row1.x, row0.y, row1.y);  // the transform without its offset
  return textureGrad(map, vec2(dot(row0.xyz, p), dot(row1.xyz, p)), linear * dx, linear * dy);
}

// The base colour texel (sRGB-decoded by the image format), white without one.
vec4 base_texel(Material m, TexCoord c) {
  return has_texture(m) ? sample_map(base_texture, m, kMapBase, c) : vec4(1.0);
}

// The emissive texel (sRGB), white without one: it multiplies the emission.
vec3 emissive_texel(Material m, TexCoord c) {
  return has_map(m, kMapEmissive) ? sample_map(emissive_texture, m, kMapEmissive, c).rgb : vec3(1.0);
}

// The occlusion factor of the ambient term: 1 + strength (texel.r - 1).
float occlusion_factor(Material m, TexCoord c) {
  if (!has_map(m, kMapOcclusion)) return 1.0;
  return 1.0 + m.map_params.x * (sample_map(occlusion_texture, m, kMapOcclusion, c).r - 1.0);
}

// The material with its maps applied at this fragment, for shade(): the base
// and params texels through the factor mapping (map_texels), the emissive
// texel on the emission, occlusion on the ambient. `base` is base_texel()
// (its alpha is the caller's). Without maps in the scene every branch folds
// away and m is returned unchanged.
Material textured_material(Material m, TexCoord c, vec4 base) {
  bool params = has_map(m, kMapParams);
  vec4 p = params ? sample_map(params_texture, m, kMapParams, c) : vec4(1.0);
  m = map_texels(m, base, has_texture(m), p, params);
  m.emission.rgb *= emissive_texel(m, c);
  float occlusion = occlusion_factor(m, c);
  m.ambient.rgb *= occlusion;
  m.map_params.w = 1.0 - occlusion;  // for the environment's diffuse (lighting.glsl)
  return m;
}

// The shading normal with the normal map applied: the texel (linear, 2t - 1,
// xy scaled by normalTexture.scale) in the tangent frame (T, B = cross(N, T) w, N)
// of the front side, T made orthogonal to N. `N` is the unit front-side
// normal. A zero tangent (no frame) leaves N as it is.
vec3 mapped_normal(Material m, TexCoord c, vec3 N, vec4 tangent) {
  if (!has_map(m, kMapNormal)) return N;
  vec3 t = tangent.xyz - N * dot(N, tangent.xyz);
  float len = length(t);
  if (!(len > 1e-20)) return N;
  t /= len;
  vec3 b = cross(N, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
  vec3 n = sample_map(normal_texture, m, kMapNormal, c).xyz * 2.0 - 1.0;
  n.xy *= m.map_params.y;
  vec3 mapped = t * n.x + b * n.y + N * n.z;
  float l = length(mapped);
  return l > 1e-20 ? mapped / l : N;
}

// The fragment's output alpha: 1 for OPAQUE; MASK discards below the cutoff
// and is 1 otherwise; BLEND keeps it for "over" blending.
float fragment_alpha(Material m, float alpha) {
  if (!(kUber || kAlphaModes) || m.texture.y == kAlphaOpaque) return 1.0;
  if (m.texture.y == kAlphaMask) {
    if (alpha < m.ambient.w) discard;
    return 1.0;
  }
  return clamp(alpha, 0.0, 1.0);
}
