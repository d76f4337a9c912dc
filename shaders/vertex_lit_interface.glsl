// The vertex-to-fragment interface of the models that light their vertices
// (vertex_lit_vertex.glsl writes it, vertex_lit_fragment.glsl reads it; define
// VKPHONG_VERTEX_LIT_VARYING as `out` or `in` first). With
// VKPHONG_FLAT_SHADING the lit values are flat: one per triangle, its
// provoking vertex's. VKPHONG_LEAN_VARYINGS (the lean pairs: single-sided,
// untextured, white) declares the front colour only.
#ifndef VKPHONG_VERTEX_LIT_INTERFACE_GLSL
#define VKPHONG_VERTEX_LIT_INTERFACE_GLSL
#ifdef VKPHONG_FLAT_SHADING
#define VKPHONG_VERTEX_LIT flat VKPHONG_VERTEX_LIT_VARYING
#else
#define VKPHONG_VERTEX_LIT VKPHONG_VERTEX_LIT_VARYING
#endif
layout(location = 0) VKPHONG_VERTEX_LIT vec3 vl_front;
#ifndef VKPHONG_LEAN_VARYINGS
layout(location = 1) VKPHONG_VERTEX_LIT vec3 vl_back;
// What the texel multiplies (ambient + diffuse), the coordinates, COLOR_0's alpha.
layout(location = 14) VKPHONG_VERTEX_LIT vec3 vl_front_textured;
layout(location = 15) VKPHONG_VERTEX_LIT vec3 vl_back_textured;
layout(location = 16) VKPHONG_VERTEX_LIT vec4 vl_uv;  // TEXCOORD_0 (xy), TEXCOORD_1 (zw)
layout(location = 17) VKPHONG_VERTEX_LIT float vl_alpha;
// The ambient term alone, for an occlusion map (written only when a material has one).
layout(location = 18) VKPHONG_VERTEX_LIT vec3 vl_front_ambient;
layout(location = 19) VKPHONG_VERTEX_LIT vec3 vl_back_ambient;
#endif
#ifdef VKPHONG_AOV
layout(location = 2) VKPHONG_VERTEX_LIT vec3 vl_front_terms[5];  // emission, ambient, diffuse, specular, transmitted
layout(location = 7) VKPHONG_VERTEX_LIT vec3 vl_back_terms[5];
layout(location = 12) VKPHONG_VERTEX_LIT vec3 vl_normal;
layout(location = 13) VKPHONG_VERTEX_LIT_VARYING float vl_depth;  // per fragment in both: depth is geometry, not shading
#endif
#undef VKPHONG_VERTEX_LIT
#endif
