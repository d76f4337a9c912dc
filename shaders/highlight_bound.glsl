// The hybrid model's per-triangle test (docs/shading-hybrid.md has the proof):
// an upper bound, over a whole triangle, on the specular term that Phong
// shading (phong.frag) would compute at any of its fragments. Where the bound
// is at most kHighlightThreshold, Gouraud's interpolated specular is used; it
// lies in [0, bound] too (a convex combination of the vertex values, which are
// the same function at the vertices), so the two differ by at most the
// threshold. Needs bindings.glsl and lighting.glsl (attenuation,
// specular_model_of, the specialization constants).
//
// The bound works with cones of directions. The fragment's normal is the
// normalised interpolation of the vertex normals, its L and V point from the
// interpolated position to the light and the eye: each is a positive
// combination of its three vertex values, so it lies in any cone of half
// angle below 90 degrees that holds those three (such a cone is convex).

// 2^-12 of linear radiance per channel: below the smallest step of an 8-bit
// sRGB preview (1/(255 x 12.92) = 3.0e-4), so leaving less than this to
// Gouraud cannot change a preview pixel by more than one step.
const float kHighlightThreshold = 1.0 / 4096.0;
// Added to every cone's half angle (radians): atan(|a x b|, a.b) of fp32 unit
// vectors is good to ~1e-7, the fragment's interpolated P and N to a few ulp.
const float kAngleSlack = 1e-4;
const float kHalfPi = 1.57079632679;
const float kPi = 3.14159265359;
// A cone half angle that means "no bound": the directions may be anything.
const float kNoCone = 4.0;

struct Cone {
  vec3 axis;
  float angle;  // half angle; >= kHalfPi: unbounded
};

// Accurate for small and large angles alike (acos loses half its digits near 1).
float angle_between(vec3 a, vec3 b) { return atan(length(cross(a, b)), dot(a, b)); }

// A cone holding the directions of a, b and c (any length, none zero), about
// their normalised sum. NaN or a half angle of 90 degrees or more: unbounded.
Cone cone_of(vec3 a, vec3 b, vec3 c) {
  a = normalize(a);
  b = normalize(b);
  c = normalize(c);
  vec3 s = a + b + c;
  float len = length(s);
  Cone k;
  k.axis = len > 1e-6 ? s / len : vec3(0.0, 0.0, 1.0);
  k.angle = max(angle_between(k.axis, a), max(angle_between(k.axis, b), angle_between(k.axis, c))) + kAngleSlack;
  if (!(len > 1e-6) || !(k.angle < kHalfPi)) k.angle = kNoCone;
  return k;
}

// Directions from the triangle's points to `target`.
Cone cone_towards(vec3 target, vec3 P[3]) { return cone_of(target - P[0], target - P[1], target - P[2]); }
// V's directions: towards the homogeneous eye (shade()'s E.xyz - E.w P; one
// direction, a cone of no width but the slack, for an orthographic camera).
Cone cone_towards_eye(vec4 E, vec3 P[3]) {
  return cone_of(E.xyz - E.w * P[0], E.xyz - E.w * P[1], E.xyz - E.w * P[2]);
}

// Bound on max(c, 0)^n over the triangle, c = R.V (Phong) or N.H (Blinn), for
// N, L, V in their cones; 0 where N.L <= 0 everywhere (no highlight is drawn).
float highlight_factor_bound(Cone N, Cone L, Cone V, uint model, float n) {
  if (N.angle >= kHalfPi || L.angle >= kHalfPi || V.angle >= kHalfPi) return 1.0;
  // N.L > 0 somewhere needs angle(N, L) < 90 degrees.
  if (angle_between(N.axis, L.axis) - N.angle - L.angle >= kHalfPi) return 0.0;
  float gap;  // a lower bound on the angle between R and V (or N and H)
  if (model == kSpecularPhong) {
    // R = reflect(-L, N) is an isometry in L and moves by at most 2 delta when
    // N turns by delta (two reflections compose to a rotation by 2 delta).
    vec3 R0 = 2.0 * dot(N.axis, L.axis) * N.axis - L.axis;
    gap = angle_between(R0, V.axis) - 2.0 * N.angle - L.angle - V.angle;
  } else {
    // H = (L + V)/|L + V| turns by at most (|dL| + |dV|) / (2 cos(alpha/2)),
    // alpha = angle(L, V) <= alpha_max along the way from the axes.
    float alpha_max = angle_between(L.axis, V.axis) + L.angle + V.angle;
    vec3 h = L.axis + V.axis;
    if (!(alpha_max < kPi - 1e-3) || !(length(h) > 1e-6)) return 1.0;
    float h_angle = (L.angle + V.angle) / (2.0 * cos(0.5 * alpha_max));
    gap = angle_between(N.axis, normalize(h)) - N.angle - h_angle;
  }
  float c = gap > 0.0 ? cos(gap) : 1.0;
  // c^n is nondecreasing in c for n >= 0 (the loader refuses negative shininess).
  return c > 0.0 ? exp2(n * log2(c)) : 0.0;
}

// One light's bound on the specular, the largest channel, for the side whose
// normals are in N. Every factor of accumulate() is bounded by its largest
// value: attenuation() at the least distance (every law is nonincreasing in d:
// the loader refuses negative coefficients), the spot factor and the
// terminator fade by 1, Schlick's W by max(ks, 1).
float light_highlight_bound(Light light, uint type, Material m, uint model, Cone N, Cone V, vec3 P[3]) {
  Cone L;
  float att = 1.0;
  if (type == kLightDirectional) {
    L.axis = normalize(-light.direction.xyz);
    L.angle = kAngleSlack;
  } else {
    vec3 c = (P[0] + P[1] + P[2]) / 3.0;
    float r = max(distance(P[0], c), max(distance(P[1], c), distance(P[2], c)));
    float d_min = max(distance(light.position.xyz, c) - r, 0.0);
    att = float(attenuation(light, type, real(d_min)));
    L = cone_towards(light.position.xyz, P);
  }
  vec3 ks = m.specular.rgb;
  vec3 weight = (kUber || kSchlick) && m.flags.w != 0u ? max(ks, vec3(1.0)) : ks;
  vec3 w = light.intensity.rgb * weight;
  float wmax = max(w.r, max(w.g, w.b));
  if (!(wmax > 0.0)) return wmax == 0.0 ? 0.0 : 1e30;  // NaN: flag
  return att * wmax * highlight_factor_bound(N, L, V, model, m.specular.w);
}

// Whether Phong's specular can exceed kHighlightThreshold anywhere on the
// triangle P with vertex normals Nv, on its front side (back: the flipped normals).
bool highlight_possible(Material m, vec3 P[3], vec3 Nv[3], bool back) {
  uint model = specular_model_of(m);
  if (!(kUber || kSpecular) || m.flags.y != kShadeLit || model == kSpecularNone) return false;
  Cone N = cone_of(Nv[0], Nv[1], Nv[2]);
  if (back) N.axis = -N.axis;
  Cone V = cone_towards_eye(frame.eye, P);
  float sum = 0.0;
  if (kUber) {
    for (uint i = 0u; i < frame.options.y; ++i) {
      Light light = light_at(i);
      sum += light_highlight_bound(light, light.kind.x, m, model, N, V, P);
    }
  } else {  // the light buffer's order, as in shade() (light_types.glsl)
#define VKPHONG_BOUND(light, type) sum += light_highlight_bound(light, type, m, model, N, V, P)
    VKPHONG_FOR_EACH_LIGHT(VKPHONG_BOUND)
#undef VKPHONG_BOUND
  }
  return !(sum <= kHighlightThreshold);  // NaN flags
}
