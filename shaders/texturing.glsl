// The base colour texture and alpha (glTF baseColorTexture, alphaMode). The
// texel (sRGB-decoded by the image format) multiplies the material colour,
// ambient and diffuse, as COLOR_0 does; alpha is baseColorFactor.a (or
// KHR_materials_common transparency) x texel.a x COLOR_0.a. Needs
// bindings.glsl and specialization.glsl.
layout(set = kSetTexture, binding = kBindingBaseTexture) uniform sampler2D base_texture;

bool has_texture(Material m) { return (kUber || kTextures) && m.texture.x != kNoTexture; }

// Texture coordinates with their screen-space derivatives, which select the
// mip level. Take them with tex_coord() at the top of main(), in uniform
// control flow and before any discard, from the interpolated TEXCOORD_n
// varying itself: every invocation of the 2x2 quad then holds a valid value.
// Why not texture() on the transformed coordinates: the KHR_texture_transform
// rows are material data, and lavapipe loaded the materials (then a storage
// buffer) only for the quad's covered pixels (its helper pixels read 0; this
// rule does not depend on how a buffer is bound), so at every quad a
// triangle edge crosses the implicit derivatives of uv' = M uv + t mixed (0, 0)
// with real coordinates: a level of detail up to the 1x1 level, i.e. lines in
// the texture's mean colour along every edge (issue 12). The varying's own
// derivatives are right in all four pixels; the transform is applied to them
// analytically in sample_texture() (d(M uv + t) = M du).
struct TexCoord {
  vec2 uv, dx, dy;  // the coordinates and their derivatives along screen x and y
};
TexCoord tex_coord(vec2 uv) { return TexCoord(uv, dFdx(uv), dFdy(uv)); }
// Coordinates constant over the primitive (flat shading's one texel per
// triangle): zero derivatives, so the base level is read with the
// magnification filter, exactly one texel value per triangle.
TexCoord constant_tex_coord(vec2 uv) { return TexCoord(uv, vec2(0.0), vec2(0.0)); }

// The one texture lookup of every shader: `tex` at c's coordinates through
// the texture transform whose rows are row0, row1 (u' = dot(row0.xyz,
// (u, v, 1)), v' likewise), with the level of detail from c's derivatives.
// Any map (emissive, normal, occlusion, metallic-roughness) goes through it:
// pass the TexCoord of the map's TEXCOORD set, taken as described above; it
// may then be called anywhere, also after a discard or in a branch. A shader
// without implicit derivatives (a compute pass) fills TexCoord.dx/dy itself.
vec4 sample_texture(sampler2D tex, TexCoord c, vec4 row0, vec4 row1) {
  vec3 p = vec3(c.uv, 1.0);
  mat2 linear = mat2(row0.x, row1.x, row0.y, row1.y);  // the transform without its offset
  return textureGrad(tex, vec2(dot(row0.xyz, p), dot(row1.xyz, p)), linear * c.dx, linear * c.dy);
}

vec4 base_texel(Material m, TexCoord c) {
  // The draw binds its material's texture as set 1.
  return has_texture(m) ? sample_texture(base_texture, c, m.uv_row0, m.uv_row1) : vec4(1.0);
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
