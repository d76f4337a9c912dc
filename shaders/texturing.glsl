// The base colour texture and alpha (glTF baseColorTexture, alphaMode). The
// texel (sRGB-decoded by the image format) multiplies the material colour,
// ambient and diffuse, as COLOR_0 does; alpha is baseColorFactor.a (or
// KHR_materials_common transparency) x texel.a x COLOR_0.a. Needs
// bindings.glsl and specialization.glsl.
layout(set = kSetTexture, binding = kBindingBaseTexture) uniform sampler2D base_texture;

bool has_texture(Material m) { return (kUber || kTextures) && m.texture.x != kNoTexture; }

vec4 base_texel(Material m, vec2 uv) {
  if (!has_texture(m)) return vec4(1.0);
  vec3 p = vec3(uv, 1.0);
  // The draw binds its material's texture as set 1.
  return texture(base_texture, vec2(dot(m.uv_row0.xyz, p), dot(m.uv_row1.xyz, p)));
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
