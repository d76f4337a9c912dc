// The lighting model, written once for every shader. Its independent twin in
// double precision is renderer/reference/lighting.cpp; docs/lighting.md states
// the conventions both follow. Vectors: L towards the light, V towards the eye.

// Closer than this, a light is "on the surface": L := N, so the point is lit
// head-on instead of getting a NaN direction.
const float kLightOnSurface = 1e-12;
// The attenuation denominator never falls below this, so f(d) stays finite as d -> 0.
const float kMinAttenuationDenominator = 1e-12;
// A half vector shorter than this means L = -V: no highlight rather than NaN.
const float kMinHalfVector = 1e-12;
const float kFloatMax = 3.402823466e38;

struct LightingTerms {
  vec3 emission;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

// max(c, 0)^n without pow's undefined cases: 0 for c <= 0 whatever n (also
// n = 0), so a negative base or 0^0 never reaches pow.
float specular_power(float c, float n) {
  return c > 0.0 ? exp2(n * log2(c)) : 0.0;
}

float attenuation(Light light, float d) {
  if (light.kind.x == kLightDirectional) return 1.0;
  float denom = light.kind.y != 0u
      ? light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d
      : d * d;
  float f = 1.0 / max(denom, kMinAttenuationDenominator);
  float range = light.direction.w;
  if (light.kind.y == 0u && range > 0.0) {
    float r = d / range;
    float window = clamp(1.0 - r * r * r * r, 0.0, 1.0);
    f *= window * window;
  }
  return f;
}

float spot_factor(Light light, vec3 L) {
  if (light.kind.x != kLightSpot) return 1.0;
  float cd = dot(light.direction.xyz, -L);
  float cos_inner = light.cone.x, cos_outer = light.cone.y;
  if (light.kind.z != 0u) return cd >= cos_outer ? specular_power(cd, light.intensity.w) : 0.0;
  // KHR_lights_punctual's recommended smooth falloff, verbatim.
  float scale = 1.0 / max(0.001, cos_inner - cos_outer);
  float t = clamp(cd * scale - cos_outer * scale, 0.0, 1.0);
  return t * t;
}

float phong_specular(vec3 N, vec3 L, vec3 V, float n) {
  vec3 R = 2.0 * dot(N, L) * N - L;  // reflect(-L, N)
  return specular_power(dot(R, V), n);
}

float blinn_specular(vec3 N, vec3 L, vec3 V, float n) {
  vec3 h = L + V;
  float len = length(h);
  return len > kMinHalfVector ? specular_power(dot(N, h / len), n) : 0.0;
}

// The whole model at world point P with unit normal N, seen from E. `color`
// is the vertex colour; it multiplies the ambient and diffuse terms only.
LightingTerms shade(Material m, vec3 P, vec3 N, vec3 E, vec3 color) {
  LightingTerms t;
  t.emission = m.emission.rgb;
  t.ambient = frame.ambient.rgb * m.ambient.rgb * color;
  t.diffuse = vec3(0.0);
  t.specular = vec3(0.0);
  if (m.flags.y == 0u) return t;  // CONSTANT: emission and ambient only

  uint model = m.flags.x;
  if (model != kSpecularNone && frame.options.x != kSpecularNone) model = frame.options.x;
  vec3 V = normalize(E - P);
  float n = m.specular.w;

  for (uint i = 0u; i < frame.options.y; ++i) {
    Light light = lights[i];
    vec3 L;
    float d;
    if (light.kind.x == kLightDirectional) {
      L = -light.direction.xyz;
      d = 0.0;
    } else {
      vec3 to_light = light.position.xyz - P;
      d = length(to_light);
      L = d > kLightOnSurface ? to_light / d : N;
    }
    vec3 w = attenuation(light, d) * spot_factor(light, L) * light.intensity.rgb;
    float NdotL = dot(N, L);
    t.diffuse += w * m.diffuse.rgb * color * max(NdotL, 0.0);
    if (NdotL > 0.0 && model != kSpecularNone) {
      float s = model == kSpecularPhong ? phong_specular(N, L, V, n) : blinn_specular(N, L, V, n);
      t.specular += w * m.specular.rgb * s;
    }
  }
  return t;
}

// What the image may hold: finite and non-negative. NaN becomes 0 and +Inf the
// largest float, so one degenerate input cannot poison a pixel or a sum over it.
vec3 sanitize(vec3 c) {
  bvec3 bad = isnan(c);
  c = mix(c, vec3(0.0), bad);
  return clamp(c, vec3(0.0), vec3(kFloatMax));
}

vec3 total(LightingTerms t) {
  return sanitize(t.emission + t.ambient + t.diffuse + t.specular);
}

// A normal that cannot be normalised (zero length, NaN) falls back to the
// triangle's own geometric normal.
vec3 usable_normal(vec3 n, vec3 face_normal) {
  float len = length(n);
  return (len > 1e-20 && !isnan(len) && !isinf(len)) ? n / len : face_normal;
}
