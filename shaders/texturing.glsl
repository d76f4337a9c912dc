// The material maps and alpha (docs/scene-format.md, "Material maps"). Every
// map is read through sample_map(), the one place a texture is sampled, so a
// change to how textures are sampled applies to every map. Needs
// bindings.glsl and specialization.glsl.
//
// Coordinates arrive as vec4: xy TEXCOORD_0, zw TEXCOORD_1; each map picks its
// set and applies its KHR_texture_transform.
layout(set = kSetTexture, binding = kBindingMaps + kMapBase) uniform sampler2D base_texture;
layout(set = kSetTexture, binding = kBindingMaps + kMapParams) uniform sampler2D params_texture;
layout(set = kSetTexture, binding = kBindingMaps + kMapEmissive) uniform sampler2D emissive_texture;
layout(set = kSetTexture, binding = kBindingMaps + kMapOcclusion) uniform sampler2D occlusion_texture;
layout(set = kSetTexture, binding = kBindingMaps + kMapNormal) uniform sampler2D normal_texture;

bool has_texture(Material m) { return (kUber || kTextures) && m.texture.x != kNoTexture; }

// Whether the material has the map in `slot`, folded to false when no
// material of the scene has one (the specialization constant per map).
bool has_map(Material m, uint slot) {
  bool any = kUber || (slot == kMapBase ? kTextures
                       : slot == kMapParams ? kParamMaps
                       : slot == kMapEmissive ? kEmissiveMaps
                       : slot == kMapOcclusion ? kOcclusionMaps
                       : kNormalMaps);
  return any && (m.maps.x & (1u << slot)) != 0u;
}

// The map's texel at the fragment: its TEXCOORD set, its transform, then the texture.
vec4 sample_map(sampler2D map, Material m, uint slot, vec4 uv) {
  vec2 st = (m.maps.y & (1u << slot)) != 0u ? uv.zw : uv.xy;
  vec3 p = vec3(st, 1.0);
  return texture(map, vec2(dot(m.uv_rows[2u * slot].xyz, p), dot(m.uv_rows[2u * slot + 1u].xyz, p)));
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

// The Blinn exponent from roughness, as the loader's shininess_from_roughness:
// n = 2/alpha^2 - 2, alpha = roughness^2, clamped to [1, 1e6] (roughness 0: 1e6).
float shininess_from_roughness(float roughness) {
  float a = roughness * roughness;
  float a2 = a * a;
  return a2 > 0.0 ? clamp(2.0 / a2 - 2.0, 1.0, 1e6) : 1e6;
}

// The material with its maps applied at this fragment, for shade(): the base
// and params texels through the material's factor mapping (kd, ks, n, the
// ambient colour), the emissive texel on the emission, occlusion on the
// ambient. `base` is base_texel() (its alpha is the caller's). Without maps
// in the scene every branch folds away and m is returned unchanged.
Material textured_material(Material m, vec4 uv, vec4 base) {
  bool params = has_map(m, kMapParams);
  vec4 p = params ? sample_map(params_texture, m, kMapParams, uv) : vec4(1.0);
  if ((has_texture(m) || params) && m.maps.z == kTexelMetallicRoughness) {
    // metallic = factor x texel.b, roughness = factor x texel.g (glTF's channels).
    vec3 c = m.pbr_colour.rgb * base.rgb;
    float metallic = clamp(m.pbr_colour.w * p.b, 0.0, 1.0);
    m.ambient.rgb = c;
    m.diffuse.rgb = c * (1.0 - metallic);
    m.specular.rgb = mix(vec3(0.04), c, metallic);
    if (params) m.specular.w = shininess_from_roughness(m.pbr_specular.w * p.g);
  } else if ((has_texture(m) || params) && m.maps.z == kTexelSpecularGlossiness) {
    // kd = diffuseFactor x diffuse texel, ks = specularFactor x texel.rgb, roughness = 1 - glossiness x texel.a.
    // The ambient colour is max(kd, ks).
    vec3 kd = m.pbr_colour.rgb * base.rgb;
    if (params) {
      m.specular.rgb = m.pbr_specular.rgb * p.rgb;
      m.specular.w = shininess_from_roughness(1.0 - clamp(m.pbr_colour.w * p.a, 0.0, 1.0));
    }
    m.ambient.rgb = max(kd, m.specular.rgb);
    m.diffuse.rgb = kd;
  } else if (has_texture(m)) {  // the texel multiplies ambient and diffuse, as COLOR_0 does
    m.ambient.rgb *= base.rgb;
    m.diffuse.rgb *= base.rgb;
  }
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
