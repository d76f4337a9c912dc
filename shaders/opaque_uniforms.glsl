// Uniform-block values the vertex stage of flat and Gouraud hides from
// lavapipe's uniform inlining. Lavapipe (Mesa 22.3) looks, when it creates a
// pipeline, for branches and loop bounds that depend on uniform-block values
// alone; a stage that has them is cloned, given the values as constants,
// optimised and compiled again on every draw that rebinds a descriptor set or
// changes push constants (every draw of a scene with several materials), and
// keeps doing so while the result is at least half the size smaller. The
// vertex stage that lights the vertices always was: ~1.5-2.5 ms per draw, and
// ~70 ms per draw with the Mesa shader cache disabled (docs/bench.md).
// Each value here goes through an OR with a zero lavapipe cannot prove zero
// (the vertex index shifted right 31 bits), so no branch depends on uniforms
// alone and the stage is compiled once. Bit-exact: x | 0 == x.
#ifndef VKPHONG_OPAQUE_UNIFORMS_GLSL
#define VKPHONG_OPAQUE_UNIFORMS_GLSL

uint g_opaque_zero = 0u;  // set by begin_opaque_uniforms()
void begin_opaque_uniforms() { g_opaque_zero = uint(gl_VertexIndex) >> 31u; }

uvec4 opaque_uniform(uvec4 v) { return v | uvec4(g_opaque_zero); }
vec4 opaque_uniform(vec4 v) { return uintBitsToFloat(floatBitsToUint(v) | uvec4(g_opaque_zero)); }

Material opaque_material(Material m) {
  m.ambient = opaque_uniform(m.ambient);
  m.diffuse = opaque_uniform(m.diffuse);
  m.specular = opaque_uniform(m.specular);
  m.emission = opaque_uniform(m.emission);
  m.transmission = opaque_uniform(m.transmission);
  m.refraction = opaque_uniform(m.refraction);
  m.flags = opaque_uniform(m.flags);
  m.texture = opaque_uniform(m.texture);
  m.maps = opaque_uniform(m.maps);
  m.pbr_colour = opaque_uniform(m.pbr_colour);
  m.pbr_specular = opaque_uniform(m.pbr_specular);
  m.map_params = opaque_uniform(m.map_params);
  for (uint i = 0u; i < 2u * kMapCount; ++i) m.uv_rows[i] = opaque_uniform(m.uv_rows[i]);
  return m;
}

Light opaque_light(Light l) {
  l.position = opaque_uniform(l.position);
  l.direction = opaque_uniform(l.direction);
  l.intensity = opaque_uniform(l.intensity);
  l.attenuation = opaque_uniform(l.attenuation);
  l.cone = opaque_uniform(l.cone);
  l.kind = opaque_uniform(l.kind);
  return l;
}

// view_proj and view_axis feed no branch.
FrameConstants opaque_frame(FrameConstants f) {
  f.eye = opaque_uniform(f.eye);
  f.ambient = opaque_uniform(f.ambient);
  f.options = opaque_uniform(f.options);
  return f;
}

#endif
