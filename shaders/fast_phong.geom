#version 450
// fast-phong (Bishop & Weimer 1986, in the sampled variant of
// docs/shading-fast-phong.md): per triangle, the full model -- shade() with
// Phong's perspective-correct interpolated, renormalised normal, position and
// colour -- at the vertices and the screen-space edge midpoints; the fragment
// shader interpolates these six values quadratically in screen space.
#extension GL_GOOGLE_include_directive : require
#include "bindings.glsl"
#include "lighting.glsl"
#include "maps.glsl"
#define FAST_PHONG_VARYING out
#include "fast_phong_interface.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

// phong.vert's outputs.
layout(location = 0) in vec3 in_position[];
layout(location = 1) in vec3 in_normal[];
layout(location = 2) in vec4 in_color[];
layout(location = 3) in vec4 in_uv[];  // TEXCOORD_0, TEXCOORD_1

void main() {
  Material m = material;
  // The buffer's face normals are in the mesh's own space; an instance's or a
  // skinned triangle's are the placed triangle's (counter-clockwise side, as
  // triangle_normal()).
  vec3 face = kInstancing || kSkinning ? cross(in_position[1] - in_position[0], in_position[2] - in_position[0])
                                      : face_normal(gl_PrimitiveIDIn);
  if (kInstancing || kSkinning) face = normalisable(face) ? normalize(face) : normalize(in_normal[0] + in_normal[1] + in_normal[2]);
  vec4 c0 = gl_in[0].gl_Position, c1 = gl_in[1].gl_Position, c2 = gl_in[2].gl_Position;
  // A vertex at or behind the eye has no screen position: interpolate in
  // object space (perspective-correct barycentrics, 3D edge midpoints) instead.
  bool screen = c0.w > 0.0 && c1.w > 0.0 && c2.w > 0.0;
  // Which side the rasteriser will draw. det[x y w] has the sign of
  // w0 w1 w2 times the NDC area; with glTF's counter-clockwise front faces and
  // the y-flipped projection (pipelines.cpp) a front face has det < 0.
  float det = determinant(mat3(c0.xyw, c1.xyw, c2.xyw));
  bool double_sided = (kUber || kDoubleSided) && m.flags.z != 0u;
  // Culling comes after this stage, so every back face reaches it: about half
  // of a closed mesh, not worth six shade() calls when the rasteriser will drop
  // it. Only clear back faces: w > 0 at every vertex, and det above 1e-6 of the
  // Hadamard bound |det| <= |c0| |c1| |c2| (fp32 rounding is ~1e-7 of it).
  // At 1920x1080 that is about half a pixel of area: a sliver thinner than
  // that is lit and left to the rasteriser, whose snapped vertices might call
  // it a front face (which only a sliver over ~100 pixels long could flip to).
  float bound = length(c0.xyw) * length(c1.xyw) * length(c2.xyw);
  if (!double_sided && screen && det > 1e-6 * bound) return;
  float side = double_sided && det > 0.0 ? -1.0 : 1.0;

  // Sample k lies on the edge from vertex i to vertex j at parameter t of the
  // 3D edge (t = 0 at the vertices). The screen-space midpoint of an edge is,
  // in 3D, at t = w_i / (w_i + w_j) (perspective-correct interpolation at s = 1/2).
  const ivec2 ends[6] = ivec2[6](ivec2(0, 0), ivec2(1, 1), ivec2(2, 2), ivec2(0, 1), ivec2(1, 2), ivec2(2, 0));
  float w[3] = float[3](c0.w, c1.w, c2.w);
  vec3 a[6], b[6];
#ifdef VKPHONG_AOV
  vec3 c[6], d[6];
#endif
  for (int k = 0; k < 6; ++k) {
    int i = ends[k].x, j = ends[k].y;
    float t = k < 3 ? 0.0 : (screen ? w[i] / (w[i] + w[j]) : 0.5);
    vec3 P = mix(in_position[i], in_position[j], t);
    vec3 N = side * usable_normal(mix(in_normal[i], in_normal[j], t), face);
    vec3 color = mix(in_color[i].rgb, in_color[j].rgb, t);
    // The params map read at the sample point; the base colour is applied per fragment.
    LightingTerms s = shade(vertex_material(m, mix(in_uv[i], in_uv[j], t)), P, N, frame.eye, color);
#ifdef VKPHONG_AOV
    a[k] = s.ambient;
    b[k] = s.diffuse;
    c[k] = s.specular;
    d[k] = s.transmitted;
#else
    // What the base texel multiplies (a metal's highlight too), and the rest
    // but the material's emission (the fragment adds it with its texel).
    a[k] = s.tinted;
    b[k] = max(total(s) - s.tinted - s.emission * float(m.flags.y != kShadeUnlit), vec3(0.0));
#endif
  }
  // Outputs are undefined after EmitVertex, so the flat ones go with every vertex.
  for (int i = 0; i < 3; ++i) {
    fp_a = a;
    fp_b = b;
#ifdef VKPHONG_AOV
    fp_c = c;
    fp_d = d;
#endif
    fp_mode = vec2(screen ? 1.0 : 0.0, side);
    vec2 bary = vec2(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0);
    fp_screen_bary = bary;
    fp_object_bary_uv = vec4(bary, in_uv[i].xy);
    fp_uv1 = in_uv[i].zw;
    fp_alpha_depth = vec2(in_color[i].a, view_depth(in_position[i]));
#ifdef VKPHONG_AOV
    fp_normal = in_normal[i];
#endif
    gl_Position = gl_in[i].gl_Position;
    gl_PrimitiveID = gl_PrimitiveIDIn;  // the fragment shader's face-normal lookup
    EmitVertex();
  }
  EndPrimitive();
}
