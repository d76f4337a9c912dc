// The material maps per fragment, and alpha (docs/scene-format.md, "Material
// maps"). Every map a fragment reads goes through sample_map(), the one place
// a fragment samples a texture, so a change to how textures are sampled
// applies to every map. Needs bindings.glsl and specialization.glsl.
#include "maps.glsl"

// The map's texel at the fragment: its coordinates, then the texture.
vec4 sample_map(sampler2D map, Material m, uint slot, vec4 uv) {
  return texture(map, map_coords(m, slot, uv));
}

// The base colour texel (sRGB-decoded by the image format), white without one.
vec4 base_texel(Material m, vec4 uv) {
  return has_texture(m) ? sample_map(base_texture, m, kMapBase, uv) : vec4(1.0);
}

// The emissive texel (sRGB), white without one: it multiplies the emission.
vec3 emissive_texel(Material m, vec4 uv) {
  return has_map(m, kMapEmissive) ? sample_map(emissive_texture, m, kMapEmissive, uv).rgb : vec3(1.0);
}

// The occlusion factor of the ambient term: 1 + strength (texel.r - 1).
float occlusion_factor(Material m, vec4 uv) {
  if (!has_map(m, kMapOcclusion)) return 1.0;
  return 1.0 + m.map_params.x * (sample_map(occlusion_texture, m, kMapOcclusion, uv).r - 1.0);
}

// The material with its maps applied at this fragment, for shade(): the base
// and params texels through the factor mapping (map_texels), the emissive
// texel on the emission, occlusion on the ambient. `base` is base_texel()
// (its alpha is the caller's). Without maps in the scene every branch folds
// away and m is returned unchanged.
Material textured_material(Material m, vec4 uv, vec4 base) {
  bool params = has_map(m, kMapParams);
  vec4 p = params ? sample_map(params_texture, m, kMapParams, uv) : vec4(1.0);
  m = map_texels(m, base, has_texture(m), p, params);
  m.emission.rgb *= emissive_texel(m, uv);
  m.ambient.rgb *= occlusion_factor(m, uv);
  return m;
}

// The shading normal with the normal map applied: the texel (linear, 2t - 1,
// xy scaled by normalTexture.scale) in the tangent frame (T, B = cross(N, T) w, N)
// of the front side, T made orthogonal to N. `N` is the unit front-side
// normal. A zero tangent (no frame) leaves N as it is.
vec3 mapped_normal(Material m, vec4 uv, vec3 N, vec4 tangent) {
  if (!has_map(m, kMapNormal)) return N;
  vec3 t = tangent.xyz - N * dot(N, tangent.xyz);
  float len = length(t);
  if (!(len > 1e-20)) return N;
  t /= len;
  vec3 b = cross(N, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
  vec3 n = sample_map(normal_texture, m, kMapNormal, uv).xyz * 2.0 - 1.0;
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
