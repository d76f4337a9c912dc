// The material maps every stage that lights may read (docs/scene-format.md,
// "Material maps"): the per-material textures of set 1, which map a material
// has, each map's coordinates, and the factor mapping of the base and params
// texels. Fragment shaders sample through texturing.glsl's sample_map(); the
// per-vertex models read the params map at their vertices (vertex_material).
// Needs bindings.glsl and specialization.glsl.
//
// Coordinates arrive as vec4: xy TEXCOORD_0, zw TEXCOORD_1; each map picks its
// set and applies its KHR_texture_transform.
#ifndef VKPHONG_MAPS_GLSL
#define VKPHONG_MAPS_GLSL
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

// The map's texture coordinates: its TEXCOORD set, then its transform.
vec2 map_coords(Material m, uint slot, vec4 uv) {
  vec2 st = (m.maps.y & (1u << slot)) != 0u ? uv.zw : uv.xy;
  vec3 p = vec3(st, 1.0);
  return vec2(dot(m.uv_rows[2u * slot].xyz, p), dot(m.uv_rows[2u * slot + 1u].xyz, p));
}

// The Blinn exponent from roughness, as the loader's shininess_from_roughness:
// n = 2/alpha^2 - 2, alpha = roughness^2, clamped to [1, 1e6] (roughness 0: 1e6).
float shininess_from_roughness(float roughness) {
  float a = roughness * roughness;
  float a2 = a * a;
  return a2 > 0.0 ? clamp(2.0 / a2 - 2.0, 1.0, 1e6) : 1e6;
}

// The factor mapping of the material's texel model, per texel: `base` the
// base colour texel (white: none), `p` the params texel (used when `params`).
// Metallic-roughness: c = factor x base, metallic = factor x p.b, roughness =
// factor x p.g; ambient c, kd c (1 - metallic), ks mix(0.04, c, metallic).
// Spec-gloss: kd = factor x base, ks = factor x p.rgb, roughness 1 - factor x
// p.a, ambient max(kd, ks). Otherwise the base texel multiplies ambient and kd.
Material map_texels(Material m, vec4 base, bool textured, vec4 p, bool params) {
  if ((textured || params) && m.maps.z == kTexelMetallicRoughness) {
    vec3 c = m.pbr_colour.rgb * base.rgb;
    float metallic = clamp(m.pbr_colour.w * p.b, 0.0, 1.0);
    m.ambient.rgb = c;
    m.diffuse.rgb = c * (1.0 - metallic);
    m.specular.rgb = mix(vec3(0.04), c, metallic);
    if (params) m.specular.w = shininess_from_roughness(m.pbr_specular.w * p.g);
  } else if ((textured || params) && m.maps.z == kTexelSpecularGlossiness) {
    vec3 kd = m.pbr_colour.rgb * base.rgb;
    if (params) {
      m.specular.rgb = m.pbr_specular.rgb * p.rgb;
      m.specular.w = shininess_from_roughness(1.0 - clamp(m.pbr_colour.w * p.a, 0.0, 1.0));
    }
    m.ambient.rgb = max(kd, m.specular.rgb);
    m.diffuse.rgb = kd;
  } else if (textured) {  // the texel multiplies ambient and diffuse, as COLOR_0 does
    m.ambient.rgb *= base.rgb;
    m.diffuse.rgb *= base.rgb;
  }
  return m;
}

// The material a per-vertex model lights a vertex with: its params map read
// at the vertex (level 0: a vertex has no footprint), the base colour left to
// the fragment stage (which scales ambient + diffuse by it).
Material vertex_material(Material m, vec4 uv) {
  if (!has_map(m, kMapParams)) return m;
  vec4 p = textureLod(params_texture, map_coords(m, kMapParams, uv), 0.0);
  return map_texels(m, vec4(1.0), false, p, true);
}
#endif
