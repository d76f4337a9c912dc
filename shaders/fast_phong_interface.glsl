// The geometry-to-fragment interface of fast-phong (fast_phong.geom writes it,
// fast_phong.frag reads it; define FAST_PHONG_VARYING as `out` or `in` first).
//
// Per triangle, flat: the lit colour at six points -- the three vertices and
// the three screen-space edge midpoints, in the order of fast_phong.geom's
// `ends` and fast_phong.frag's quadratic_weights --
// for each interpolated quantity. The fragment evaluates the quadratic
// Lagrange polynomial through them (quadratic_weights). Locations: lavapipe
// allows 128 geometry-output and fragment-input components (32 locations);
// the AOV build uses 29.
//
// Beauty build: A = ambient + diffuse (what the texel multiplies), B = specular
// + transmitted. AOV build: A = ambient, B = diffuse, C = specular,
// D = transmitted (and the beauty is their sum). Emission is a per-material
// constant and is read from the material in the fragment shader.
layout(location = 0) flat FAST_PHONG_VARYING vec3 fp_a[6];
layout(location = 6) flat FAST_PHONG_VARYING vec3 fp_b[6];
#ifdef VKPHONG_AOV
layout(location = 12) flat FAST_PHONG_VARYING vec3 fp_c[6];
layout(location = 18) flat FAST_PHONG_VARYING vec3 fp_d[6];
#endif
// Barycentrics linear in screen space: the polynomial's variables.
layout(location = 24) noperspective FAST_PHONG_VARYING vec2 fp_screen_bary;
// xy: perspective-correct barycentrics, used instead where a vertex is behind
// the eye (w <= 0), which has no screen-space position; zw: TEXCOORD_0.
layout(location = 25) FAST_PHONG_VARYING vec4 fp_object_bary_uv;
layout(location = 29) FAST_PHONG_VARYING vec2 fp_uv1;  // TEXCOORD_1
// x: COLOR_0's alpha; y: distance along the view axis (AOV depth).
layout(location = 26) FAST_PHONG_VARYING vec2 fp_alpha_depth;
// x: 1 if the polynomial is in screen-space barycentrics, 0 if perspective-correct;
// y: +1 if lit as a front face, -1 as a back face (double-sided materials).
layout(location = 27) flat FAST_PHONG_VARYING vec2 fp_mode;
#ifdef VKPHONG_AOV
layout(location = 28) FAST_PHONG_VARYING vec3 fp_normal;  // interpolated vertex normal, not yet flipped
#endif
