// The lighting model, written once for every shader. Its independent twin in
// double precision is renderer/reference/lighting.cpp; docs/lighting.md states
// the conventions both follow. Vectors: L towards the light, V towards the eye.
#include "precision.glsl"
#include "specialization.glsl"
#include "environment.glsl"

// 1e-12 in fp32 and fp64; fp16 cannot hold it (its smallest normal number is
// 6.1e-5), so there the guards below use that instead.
#if VKPHONG_PRECISION == 16
const real kTiny = real(6.103515625e-5);
#else
const real kTiny = real(1e-12);
#endif
// Closer than this, a light is "on the surface": L := N, so the point is lit
// head-on instead of getting a NaN direction.
const real kLightOnSurface = kTiny;
// The attenuation denominator never falls below this, so f(d) stays finite as d -> 0.
const real kMinAttenuationDenominator = kTiny;
// A half vector shorter than this means L = -V: no highlight rather than NaN.
const real kMinHalfVector = kTiny;
// The highlight fades in over 0 < N.L < this, so it does not pop at the terminator.
const real kTerminatorWidth = real(0.01);

struct LightingTerms {
  vec3 emission;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  vec3 transmitted;
  // The part of the total the base colour multiplies (scene.h Material's
  // tint): the per-vertex models scale it by the base texel per fragment.
  vec3 tinted;
};

// COLOR_0's tint (scene.h Material): kd' = kd c, ks' = (ks - t) + t c,
// ka' = u + (ka - u) c with t = refraction.yzw, u = (ks - t) emission.w.
vec3 specular_untinted(Material m) { return max(m.specular.rgb - m.refraction.yzw, vec3(0.0)); }
vec3 ambient_untinted(Material m) { return specular_untinted(m) * m.emission.w; }

// max(c, 0)^n without pow's undefined cases: 0 for c <= 0 whatever n (also
// n = 0), so a negative base or 0^0 never reaches pow.
real specular_power(real c, real n) {
  return c > real(0) ? real_exp2(n * real_log2(c)) : real(0);
}

real attenuation(Light light, uint type, real d) {
  if (type == kLightDirectional) return real(1);
  // In specialised builds a law the scene does not use is never tested for.
  bool custom = kUber ? light.kind.y != 0u
                      : kCustomAttenuation && (!(kInverseSquare || kRangeWindow) || light.kind.y != 0u);
  real3 a = real3(light.attenuation.xyz);
  real denom = custom ? a.x + a.y * d + a.z * d * d : d * d;
  real f = real(1) / max(denom, kMinAttenuationDenominator);
  real range = real(light.direction.w);
  if ((kUber || kRangeWindow) && !custom && range > real(0)) {
    real r = d / range;
    real window = clamp(real(1) - r * r * r * r, real(0), real(1));
    f *= window * window;
  }
  return f;
}

real spot_factor(Light light, uint type, real3 L) {
  if (type != kLightSpot) return real(1);
  real cd = dot(real3(light.direction.xyz), -L);
  real cos_inner = real(light.cone.x), cos_outer = real(light.cone.y);
  bool warn = kUber ? light.kind.z != 0u : kWarnSpot && (!kSmoothSpot || light.kind.z != 0u);
  if (warn) return cd >= cos_outer ? specular_power(cd, real(light.intensity.w)) : real(0);
  // KHR_lights_punctual's recommended smooth falloff, verbatim.
  real scale = real(1) / max(real(0.001), cos_inner - cos_outer);
  real t = clamp(cd * scale - cos_outer * scale, real(0), real(1));
  return t * t;
}

// The highlight's cosine, R.V (Phong) or N.H (Blinn); 0 where H is undefined.
// The caller raises it to n once: a shader runs both sides of a per-material
// choice for every fragment, so one power instead of one per model.
real highlight_cosine(uint model, real3 N, real3 L, real3 V) {
  if (model == kSpecularPhong) {
    real3 R = real(2) * dot(N, L) * N - L;  // reflect(-L, N)
    return dot(R, V);
  }
  real3 h = L + V;
  real len = length(h);
  return len > kMinHalfVector ? dot(N, h / len) : real(0);
}

// smoothstep(0, kTerminatorWidth, N.L), written out so every precision agrees.
real terminator_fade(real n_dot_l) {
  real t = clamp(n_dot_l / kTerminatorWidth, real(0), real(1));
  return t * t * (real(3) - real(2) * t);
}

// Schlick: W = ks + (1 - ks)(1 - N.L)^5 in place of ks.
real3 schlick_weight(real3 ks, real n_dot_l) {
  real m = real(1) - clamp(n_dot_l, real(0), real(1));
  return ks + (real3(1) - ks) * (m * m * m * m * m);
}

// The lecture's H' = (-L - eta V)/(eta - 1), normalised; the division only
// scales (and for eta < 1 flips) it, so normalising the numerator keeps the
// direction for eta > 1 and stays continuous through eta = 1. Where the
// numerator vanishes (eta = 1, V = -L) H' is its limit from eta > 1: L.
real3 transmitted_half_vector(real3 L, real3 V, real eta) {
  real3 h = -L - eta * V;
  real len = length(h);
  return len > kMinHalfVector ? h / len : L;
}

// What the light loop needs besides the light: the point, the material's
// parameters and the running sums.
struct Surface {
  real3 P, N, V, kd, ks, kt;
  real n, eta, nt;
  uint specular_model;
  bool schlick, transmits;
};

// One light at s: the direction L towards it, its weight w (intensity x
// attenuation x spot factor) and N.L. `type` is a constant in specialised
// builds (one loop per light type), so the branches on it fold away.
struct LightSample {
  real3 L, w;
  real n_dot_l;
};
LightSample light_sample(Light light, uint type, Surface s) {
  LightSample ls;
  real d;
  if (type == kLightDirectional) {
    ls.L = -real3(light.direction.xyz);
    d = real(0);
  } else {
    real3 to_light = real3(light.position.xyz) - s.P;
    d = length(to_light);
    ls.L = d > kLightOnSurface ? to_light / d : s.N;
  }
  ls.w = attenuation(light, type, d) * spot_factor(light, type, ls.L) * real3(light.intensity.rgb);
  ls.n_dot_l = dot(s.N, ls.L);
  return ls;
}

bool has_highlight(Surface s, LightSample ls) {
  return (kUber || kSpecular) && ls.n_dot_l > real(0) && s.specular_model != kSpecularNone;
}
// The highlight's and the transmission's terms of one light (read where
// has_highlight() and s.transmits say they exist).
real3 highlight_term(Surface s, LightSample ls) {
  real spec = specular_power(highlight_cosine(s.specular_model, s.N, ls.L, s.V), s.n);
  real3 weight = (kUber || kSchlick) && s.schlick ? schlick_weight(s.ks, ls.n_dot_l) : s.ks;
  return ls.w * weight * (spec * terminator_fade(ls.n_dot_l));
}
real3 transmission_term(Surface s, LightSample ls) {
  real3 H = transmitted_half_vector(ls.L, s.V, s.eta);
  return ls.w * s.kt * specular_power(dot(s.N, H), s.nt);
}

// One light's contribution.
void accumulate(Light light, uint type, Surface s, inout real3 diffuse, inout real3 specular,
                inout real3 transmitted) {
  LightSample ls = light_sample(light, type, s);
  diffuse += ls.w * s.kd * max(ls.n_dot_l, real(0));
  if (has_highlight(s, ls)) specular += highlight_term(s, ls);
  if ((kUber || kTransmission) && s.transmits) transmitted += transmission_term(s, ls);
}

#ifdef VKPHONG_TILED_LIGHTS
#include "tiled_lights.glsl"  // accumulate_tiled(): the lights of the fragment's screen tile
#endif

// The environment's two terms at s: occlusion x kd x E(N)/pi, and ks x the
// lobe's weight x the lobe average about R = reflect(-V, N). Evaluated in
// fp32 (the prefiltered buffer's precision), then taken to `real`.
void accumulate_environment(Surface s, real occlusion, inout real3 ambient, inout real3 specular) {
  vec3 N = vec3(s.N), V = vec3(s.V);
  ambient += occlusion * s.kd * real3(environment_irradiance(N));
  if ((kUber || kSpecular) && s.specular_model != kSpecularNone) {
    float m = environment_lobe_exponent(s.specular_model, float(s.n));
    vec3 R = 2.0 * dot(N, V) * N - V;
    specular += s.ks * real3(environment_lobe_weight(m) * environment_lobe(R, m));
  }
}

// The material's highlight model after --specular (frame.options.x), which
// overrides it unless the material has none. hybrid.geom's bound reads it too.
uint specular_model_of(Material m) {
  return m.flags.x != kSpecularNone && frame.options.x != kSpecularNone ? frame.options.x : m.flags.x;
}

// The whole model at world point P with unit normal N, seen from the
// homogeneous eye E (gpu_types.h FrameConstants::eye): V = normalize(E.xyz -
// E.w P), towards a perspective camera's position (w = 1), or an
// orthographic camera's constant direction (w = 0, the eye at infinity). `color`
// is the vertex colour; it tints the material as the tint fields say (above).
// The terms are not guarded here: non-finite values (an fp16 overflow, say)
// are made finite once, where they leave the shader (finite.glsl).
LightingTerms shade(Material m, vec3 P_in, vec3 N_in, vec4 E_in, vec3 color_in) {
  real3 color = real3(color_in);
  real3 ka_fixed = real3(ambient_untinted(m)), ks_fixed = real3(specular_untinted(m));
  real3 ka_tinted = real3(m.ambient.rgb) - ka_fixed, ks_tinted = real3(m.refraction.yzw) * color;
  real3 Ia = real3(frame.ambient.rgb);
  real3 ambient = Ia * (ka_fixed + ka_tinted * color);
  real3 diffuse = real3(0), specular = real3(0), transmitted = real3(0);
  real3 environment_diffuse = real3(0), environment_specular = real3(0);
  real3 ks = ks_fixed + ks_tinted;

  if (m.flags.y == kShadeLit) {  // lit: not CONSTANT (emission and ambient only) nor unlit
    Surface s;
    s.P = real3(P_in);
    s.N = real3(N_in);
    s.V = normalize(real3(E_in.xyz) - real(E_in.w) * s.P);
    s.kd = real3(m.diffuse.rgb) * color;
    s.ks = ks;
    s.kt = real3(m.transmission.rgb);
    s.n = real(m.specular.w);
    s.nt = real(m.transmission.w);
    s.eta = real(m.refraction.x);
    s.specular_model = specular_model_of(m);
    s.schlick = m.flags.w != 0u;
    s.transmits = any(greaterThan(m.transmission.rgb, vec3(0.0)));

    if (kUber) {
      for (uint i = 0u; i < frame.options.y; ++i) {
        Light light = light_at(i);
        accumulate(light, light.kind.x, s, diffuse, specular, transmitted);
      }
    } else {  // each type's lights with a constant count, in the light buffer's order (light_types.glsl)
#ifdef VKPHONG_TILED_LIGHTS
      if (kTiledLights) accumulate_tiled(s, diffuse, specular, transmitted); else
#endif
      {
#define VKPHONG_ACCUMULATE(light, type) accumulate(light, type, s, diffuse, specular, transmitted)
      VKPHONG_FOR_EACH_LIGHT(VKPHONG_ACCUMULATE)
#undef VKPHONG_ACCUMULATE
      }
    }
    // --- environment light (environment.glsl): its diffuse joins the ambient
    // term it generalises, its reflection the specular term.
    if (kEnvironment) {
      accumulate_environment(s, real(1.0 - m.map_params.w), environment_diffuse, environment_specular);
      ambient += environment_diffuse;
      specular += environment_specular;
    }
    // --- end environment light
  }
  LightingTerms t;
  bool unlit = m.flags.y == kShadeUnlit;
  t.emission = unlit ? m.diffuse.rgb * color_in
               : m.flags.y == kShadeColoredEmission ? m.emission.rgb * color_in : m.emission.rgb;
  t.ambient = unlit ? vec3(0.0) : vec3(ambient);
  t.diffuse = vec3(diffuse);
  t.specular = vec3(specular);
  t.transmitted = vec3(transmitted);
  // The highlight's tinted share: ks_tinted / ks of it, per channel.
  vec3 share = vec3(ks_tinted / max(ks, real3(kTiny)));
  t.tinted = unlit ? t.emission : vec3(Ia * ka_tinted * color) + t.diffuse + t.specular * share;
  // The AOV frame of the environment's layers (specialization.glsl): its
  // ambient and specular outputs carry the environment's two terms alone, so
  // every model's interpolation and per-fragment texel scaling treat them as
  // they treat the whole terms in the main frame; the rest is not read.
  if (kEnvironmentLayers) {
    t.emission = t.diffuse = t.transmitted = vec3(0.0);
    t.ambient = vec3(environment_diffuse);  // 0 unless lit
    t.specular = vec3(environment_specular);
  }
  return t;
}

vec3 total(LightingTerms t) {
  return t.emission + t.ambient + t.diffuse + t.specular + t.transmitted;
}

// A normal that cannot be normalised (zero length, NaN) falls back to the
// triangle's own geometric normal.
bool normalisable(vec3 n) {
  float len = length(n);
  return len > 1e-20 && len <= 3.402823466e38;  // false for NaN (every comparison is) and Inf
}
vec3 usable_normal(vec3 n, vec3 face_normal) { return normalisable(n) ? n / length(n) : face_normal; }
