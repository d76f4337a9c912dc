// The material maps every stage that lights may read (docs/scene-format.md,
// "Material maps"): the per-material textures of set 1, which map a material
// has, each map's coordinates, and the factor mapping of the base and params
// texels. Fragment shaders sample through texturing.glsl's sample_map(); the
// per-vertex models read the params map at their vertices (vertex_material).
// Needs bindings.glsl and specialization.glsl. The slots, samplers and their
// constants come from the C++ table kMapSlots (renderer/scene/map_slots.h) as
// the generated material_maps.glsl.
//
// Coordinates arrive as vec4: xy TEXCOORD_0, zw TEXCOORD_1; each map picks its
// set and applies its KHR_texture_transform.
#ifndef VKPHONG_MAPS_GLSL
#define VKPHONG_MAPS_GLSL
#include "material_maps.glsl"

bool has_texture(Material m) { return (kUber || kTextures) && m.texture.x != kNoTexture; }

// Whether the material has the map in `slot`, folded to false when no
// material of the scene has one (the specialization constant per map).
bool has_map(Material m, uint slot) {
  bool any = kUber || VKPHONG_MAP_IN_USE(slot);
  return any && (m.maps.x & (1u << slot)) != 0u;
}

// The map's texture coordinates: its TEXCOORD set, then its transform.
vec2 map_coords(Material m, uint slot, vec4 uv) {
  vec2 st = (m.maps.y & (1u << slot)) != 0u ? uv.zw : uv.xy;
  vec3 p = vec3(st, 1.0);
  return vec2(dot(m.uv_rows[2u * slot].xyz, p), dot(m.uv_rows[2u * slot + 1u].xyz, p));
}

// The derived pbr mapping, as the loader's scene/pbr_mapping.cpp (the
// contract: docs/scene-format.md, "Derived mapping of the pbr materials").
// The Blinn exponent n = 2/alpha^2 - 2, alpha = roughness^2, in [0, 1e6]
// (roughness 0: 1e6).
float shininess_from_roughness(float roughness) {
  float r = clamp(roughness, 0.0, 1.0);
  float a = r * r;
  float a2 = a * a;
  return a2 > 0.0 ? clamp(2.0 / a2 - 2.0, 0.0, 1e6) : 1e6;
}

// E(r), the glTF lobe's head-on albedo (the loader's polynomial fit).
float pbr_lobe_albedo(float roughness) {
  float r = clamp(roughness, 0.0, 1.0);
  float loss = r * r * r * (0.7308 + r * (-5.7452 + r * (21.3175 + r * (-24.5617 + r * 8.9528))));
  return clamp(1.0 - loss, 0.0, 1.0);
}

// ks / F0 = (n + 2)/8 E(r) / (1 - 2^-(n + 2)/2); sets n and the tint's
// ambient_per_specular (E / scale) on m.
float pbr_lobe(inout Material m, float roughness) {
  float n = shininess_from_roughness(roughness);
  float E = pbr_lobe_albedo(roughness);
  float scale = (n + 2.0) / 8.0 * E / (1.0 - exp2(-(n + 2.0) / 2.0));
  m.specular.w = n;
  m.emission.w = E / scale;
  return scale;
}

// The factor mapping of the material's texel model, per texel: `base` the
// base colour texel (white: none), `p` the params texel (used when `params`).
// Metallic-roughness: c = factor x base, metallic = factor x p.b, roughness =
// factor x p.g; F0 = mix(0.04, c, metallic), kd = 0.96 c (1 - metallic),
// ks = F0 scale, ka = kd + F0 E, metallic c's share of ks tinted.
// Spec-gloss: F0 = factor x p.rgb, roughness 1 - factor x p.a, kd = factor x
// base x (1 - max F0), ks = F0 scale, ka = kd + F0 E, nothing of ks tinted.
// Otherwise the base texel multiplies ambient and kd.
Material map_texels(Material m, vec4 base, bool textured, vec4 p, bool params) {
  if ((textured || params) && m.maps.z == kTexelMetallicRoughness) {
    vec3 c = m.pbr_colour.rgb * base.rgb;
    float metallic = clamp(m.pbr_colour.w * (params ? p.b : 1.0), 0.0, 1.0);
    float roughness = m.pbr_specular.w * (params ? p.g : 1.0);
    float scale = pbr_lobe(m, roughness);
    vec3 f0 = mix(vec3(0.04), c, metallic);
    m.diffuse.rgb = 0.96 * (1.0 - metallic) * c;
    m.specular.rgb = f0 * scale;
    m.refraction.yzw = metallic * c * scale;
    m.ambient.rgb = m.diffuse.rgb + f0 * (m.emission.w * scale);
  } else if ((textured || params) && m.maps.z == kTexelSpecularGlossiness) {
    vec3 f0 = clamp(m.pbr_specular.rgb * (params ? p.rgb : vec3(1.0)), 0.0, 1.0);
    float glossiness = clamp(m.pbr_colour.w * (params ? p.a : 1.0), 0.0, 1.0);
    float scale = pbr_lobe(m, 1.0 - glossiness);
    m.diffuse.rgb = m.pbr_colour.rgb * base.rgb * (1.0 - max(f0.r, max(f0.g, f0.b)));
    m.specular.rgb = f0 * scale;
    m.refraction.yzw = vec3(0.0);
    m.ambient.rgb = m.diffuse.rgb + f0 * (m.emission.w * scale);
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
