// Phong's light loop past the baked light count, over the lights that matter
// to the fragment's screen tile (renderer/frame/light_tiles.h culls them on the
// host, with the error bound of docs/lighting.md, "Many lights"). Included by
// lighting.glsl after accumulate() when the including stage defines
// VKPHONG_TILED_LIGHTS (phong_tiled.frag, phong_tiled_lean.frag); used where kTiledLights is set.
//
// Why this shape: lavapipe compiles every memory load in a fragment shader into
// an 8-lane gather (~18 instructions a dword), so a loop over lights read by
// index pays ~6 gathers a point light. Here a subgroup (on lavapipe the 8 lanes
// of a 4x2 pixel half of a 4x4 block, always inside one 16-pixel tile) walks
// one list: each lane loads one dword of the light and a constant-index
// shuffle hands it to all, 2 gathers a point light, 3 a spot (kLaneLoads); the
// tile's bits are read once per fragment. Measured (docs/performance.md,
// "Many lights"): what a light costs is the arithmetic, ~130 instructions a
// light per 8 fragments, and above all the waits inside it, the square root
// and the division that every later term of the light used to wait for; hence
// one division a light and a highlight test without either.
#ifndef VKPHONG_TILED_LIGHTS_GLSL
#define VKPHONG_TILED_LIGHTS_GLSL
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_vote : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_shuffle : require

// The light buffer as dwords: light i is words [6 i, 6 i + 6) (Light's six vec4s).
layout(set = 0, binding = kBindingTiledLights, std140) uniform TiledLightBlock {
  uvec4 tiled_light_words[kMaxTiledLights * 6];
};
// Per tile, words_per_tile() words: the point lights' bits, then the spot lights'.
layout(set = 0, binding = kBindingLightTiles, std430) readonly buffer LightTileBlock { uint light_tile_bits[]; };

uint point_words() { return (kPointLights + 31u) / 32u; }
uint words_per_tile() { return point_words() + (kSpotLights + 31u) / 32u; }

// Light i of the buffer. With kLaneLoads lane k loads dword k of each 8-dword
// third (lavapipe runs every lane, also uncovered ones, so every lane's load
// happens); the fields the caller uses are shuffled to every lane (a
// constant-index shuffle is one broadcast on lavapipe; subgroupBroadcast first
// looks for an active lane), the rest fold away.
uint lane_dword(uint vec4_index) {
  uint lane = gl_SubgroupInvocationID & 7u;
  return tiled_light_words[vec4_index + lane / 4u][lane % 4u];
}
#define VKPHONG_LANE_FLOAT4(w, k) \
  vec4(uintBitsToFloat(subgroupShuffle(w, k)), uintBitsToFloat(subgroupShuffle(w, k + 1u)), \
       uintBitsToFloat(subgroupShuffle(w, k + 2u)), uintBitsToFloat(subgroupShuffle(w, k + 3u)))
Light tiled_light_words_of(uint i) {
  if (!kLaneLoads)
    return Light(uintBitsToFloat(tiled_light_words[6u * i]), uintBitsToFloat(tiled_light_words[6u * i + 1u]),
                 uintBitsToFloat(tiled_light_words[6u * i + 2u]), uintBitsToFloat(tiled_light_words[6u * i + 3u]),
                 uintBitsToFloat(tiled_light_words[6u * i + 4u]), tiled_light_words[6u * i + 5u]);
  uint a = lane_dword(6u * i), b = lane_dword(6u * i + 2u), c = lane_dword(6u * i + 4u);
  Light l;
  l.position = VKPHONG_LANE_FLOAT4(a, 0u);
  l.direction = VKPHONG_LANE_FLOAT4(a, 4u);
  l.intensity = VKPHONG_LANE_FLOAT4(b, 0u);
  l.attenuation = VKPHONG_LANE_FLOAT4(b, 4u);
  l.cone = VKPHONG_LANE_FLOAT4(c, 0u);
  l.kind = uvec4(subgroupShuffle(c, 4u), subgroupShuffle(c, 5u), subgroupShuffle(c, 6u), subgroupShuffle(c, 7u));
  return l;
}
// Light i of type `type`: a point light's intensity sits in its direction's
// xyz in this buffer (tiled_lighting.cpp; a point light has no direction), so
// its terms read dwords 0-7 alone, one lane load, unless its attenuation is
// custom.
Light tiled_light(uint i, uint type) {
  Light l = tiled_light_words_of(i);
  if (type == kLightPoint) l.intensity.rgb = l.direction.xyz;
  return l;
}
#undef VKPHONG_LANE_FLOAT4

// light_sample() with one division a light instead of four: 1/d once, then
// L = t/d, N.L = (N.t)/d and the inverse square 1/d^2 from it. The square
// root and the division are the longest wait of a light on lavapipe, so as
// little as possible waits for them: N.t, and the first walk's highlight test
// (tiled_highlight_seen()), do not. The same values up to fp32's rounding (a
// few ulp): min(1/d^2, 1/tiny) is 1/max(d^2, tiny), and within
// kLightOnSurface L is N as there; the laws that need more (a custom
// denominator, the range window) are attenuation()'s own.
LightSample tiled_light_sample(Light light, uint type, Surface s) {
  real3 to_light = real3(light.position.xyz) - s.P;
  real d = length(to_light), inv_d = real(1) / d;
  bool near = !(d > kLightOnSurface);
  LightSample ls;
  ls.L = near ? s.N : to_light * inv_d;
  ls.n_dot_l = near ? dot(s.N, s.N) : dot(s.N, to_light) * inv_d;
  bool custom = kCustomAttenuation && (!(kInverseSquare || kRangeWindow) || light.kind.y != 0u);
  bool windowed = kRangeWindow && real(light.direction.w) > real(0);
  real f = custom || windowed ? attenuation(light, type, d)
                              : min(inv_d * inv_d, real(1) / kMinAttenuationDenominator);
  ls.w = f * spot_factor(light, type, ls.L) * real3(light.intensity.rgb);
  return ls;
}

// highlight_cosine() with Phong's R.V as 2 (N.L)(N.V) - L.V (the same value,
// R = 2 (N.L) N - L, up to rounding), N.V once per fragment: 2 operations a
// light in place of R's 7.
real tiled_highlight_cosine(Surface s, LightSample ls, real n_dot_v) {
  if (s.specular_model == kSpecularPhong) return real(2) * ls.n_dot_l * n_dot_v - dot(ls.L, s.V);
  return highlight_cosine(s.specular_model, s.N, ls.L, s.V);
}
// Whether the highlight of `light` at s can be above the light's skip cosine
// c_min (Light.position.w of this buffer, never negative: renderer/frame/
// light_tiles.h highlight_skip_cosine()). For Phong from t = the light's
// position - P, without the square root: c d = 2 (N.t)(N.V) - t.V with d = |t|,
// and c > c_min >= 0 is c d > 0 and (c d)^2 > c_min^2 d^2 (where c <= 0 the
// highlight is exactly 0, so a test that is only true where c > 0 is exact
// there for any c_min). Within kLightOnSurface L = N, so c = N.V.
bool tiled_highlight_seen(Surface s, Light light, LightSample ls, real n_dot_v) {
  if (!has_highlight(s, ls)) return false;
  real c_min = real(light.position.w);
  if (s.specular_model != kSpecularPhong) return tiled_highlight_cosine(s, ls, n_dot_v) > c_min;
  // In fp32 whatever the precision: fp16's squares would overflow past d = 255.
  vec3 t = light.position.xyz - vec3(s.P), N = vec3(s.N), V = vec3(s.V);
  float cd = 2.0 * dot(N, t) * float(n_dot_v) - dot(t, V), c2 = max(light.position.w, 0.0);
  bool near = !(length(t) > float(kLightOnSurface));
  return near ? n_dot_v > c_min : cd > 0.0 && cd * cd > c2 * c2 * dot(t, t);
}
real3 tiled_highlight_term(Surface s, LightSample ls, real n_dot_v) {
  real spec = specular_power(tiled_highlight_cosine(s, ls, n_dot_v), s.n);
  real3 weight = (kUber || kSchlick) && s.schlick ? schlick_weight(s.ks, ls.n_dot_l) : s.ks;
  return ls.w * weight * (spec * terminator_fade(ls.n_dot_l));
}

// The tile whose list this subgroup walks: its lanes' own when they share one,
// else the list of every light (frame.options.w), which holds for any lane.
uint tile_list() {
  uvec2 tile = uvec2(gl_FragCoord.xy) / kLightTilePixels;
  uint t = tile.y * frame.options.z + tile.x;
  t = subgroupAllEqual(t) ? t : frame.options.w;
  return subgroupBroadcastFirst(t);
}

// Word w of the list's bits, the same value in every lane: a storage-buffer
// load is masked by coverage on lavapipe (an uncovered lane reads 0), so the
// first active lane's word is broadcast to all, which keeps every lane's loop
// (and so every lane's lane loads) in step.
uint tile_word(uint list, uint w) { return subgroupBroadcastFirst(light_tile_bits[list * words_per_tile() + w]); }

// `v` ORed over the 8 lanes of the subgroup, in every lane: constant-index
// shuffles (one broadcast each on lavapipe, every lane running).
uint lanes_or(uint v) {
  uint r = 0u;
  for (uint k = 0u; k < 8u; ++k) r |= subgroupShuffle(v, k);
  return r;
}

// The first walk's terms of light i (bit `bit` of its word) at s: its diffuse
// without kd (the caller multiplies the sum by kd once) into `lit`, its
// transmission, and its bit into `noted` where the highlight cosine is above
// the light's skip cosine (Light.position.w of this buffer: below it the
// highlight is bounded by the frame's error share, docs/lighting.md, "Many
// lights"). `counted` false: a light already counted (a later light of the
// walk's four when the word has no light left for it: the first again), which
// adds nothing; its bit is the first light's, with the same cosine, so `noted`
// is unchanged.
void tiled_first_terms(uint i, uint bit, uint type, Surface s, real n_dot_v, bool counted, inout real3 lit,
                       inout real3 transmitted, inout uint noted) {
  Light l = tiled_light(i, type);
  LightSample ls = tiled_light_sample(l, type, s);
  lit += ls.w * (counted ? max(ls.n_dot_l, real(0)) : real(0));
  if ((kUber || kTransmission) && s.transmits && counted) transmitted += transmission_term(s, ls);
  noted |= tiled_highlight_seen(s, l, ls, n_dot_v) ? 1u << bit : 0u;
}

// The list's lights of one type (its words [first_word, first_word + words)),
// light index `first` + bit; the bit count is the same on every lane, so each
// loop ends for all lanes at once. A word's lights are walked twice: first
// every term but the highlight, four lights an iteration (a quarter of the
// loop's bookkeeping, and four independent chains of work for the CPU to
// overlap while one waits on its square root and division; a tile that keeps
// fewer lights than a multiple of four evaluates up to three for nothing),
// noting the lights whose highlight some lane needs; then the highlights of
// the lights some lane noted. Both walks are do-whiles: lavapipe runs a while
// loop's body once more than it has iterations (the exit test comes first,
// then the body under the emptied mask, then the branch back), a do-while's
// test comes after the body; a light read with no bit left (the first of a
// word without lights) is not counted, and its noted bit is masked out by
// `bits`. With lane loads the noted bits are shared by
// the subgroup's lanes; elsewhere every light's highlight is evaluated.
#define VKPHONG_TILED_LOOP(type, first_word, words, first)                                      \
  for (uint w = 0u; w < (words); ++w) {                                                          \
    uint bits = tile_word(list, (first_word) + w), rest = bits, noted = 0u;                      \
    do {                                                                                         \
      bool has1 = rest != 0u;                                                                    \
      uint bit = has1 ? uint(findLSB(rest)) : 0u;                                                \
      rest &= rest - 1u;                                                                         \
      bool has2 = rest != 0u;                                                                    \
      uint bit2 = has2 ? uint(findLSB(rest)) : bit;                                              \
      rest &= rest - 1u;                                                                         \
      bool has3 = rest != 0u;                                                                    \
      uint bit3 = has3 ? uint(findLSB(rest)) : bit;                                              \
      rest &= rest - 1u;                                                                         \
      bool has4 = rest != 0u;                                                                    \
      uint bit4 = has4 ? uint(findLSB(rest)) : bit;                                              \
      rest &= rest - 1u;                                                                         \
      tiled_first_terms((first) + 32u * w + bit, bit, type, s, n_dot_v, has1, lit, transmitted, noted); \
      tiled_first_terms((first) + 32u * w + bit2, bit2, type, s, n_dot_v, has2, lit, transmitted, noted); \
      tiled_first_terms((first) + 32u * w + bit3, bit3, type, s, n_dot_v, has3, lit, transmitted, noted); \
      tiled_first_terms((first) + 32u * w + bit4, bit4, type, s, n_dot_v, has4, lit, transmitted, noted); \
    } while (rest != 0u);                                                                        \
    rest = kLaneLoads ? lanes_or(noted) & bits : bits;                                           \
    if (kUber || kSpecular) do {                                                                 \
      bool has = rest != 0u;                                                                     \
      uint bit = has ? uint(findLSB(rest)) : 0u;                                                 \
      rest &= rest - 1u;                                                                         \
      LightSample ls = tiled_light_sample(tiled_light((first) + 32u * w + bit, type), type, s);    \
      if (has && has_highlight(s, ls)) specular += tiled_highlight_term(s, ls, n_dot_v);         \
    } while (rest != 0u);                                                                        \
  }

// Every light of the list, type by type in the buffer's order (the order the
// untiled loops add them in); directional lights are never culled.
void accumulate_tiled(Surface s, inout real3 diffuse, inout real3 specular, inout real3 transmitted) {
  for (uint i = 0u; i < kDirectionalLights; ++i)
    accumulate(tiled_light(i, kLightDirectional), kLightDirectional, s, diffuse, specular, transmitted);
  uint list = tile_list();
  real n_dot_v = dot(s.N, s.V);
  real3 lit = real3(0);  // the point and spot lights' diffuse over kd
  // A loop runs its body at least once on lavapipe (its exit is a mask), so
  // a type without lights has no loop at all (the condition is a constant).
  if (kPointLights > 0u) {
    VKPHONG_TILED_LOOP(kLightPoint, 0u, point_words(), kDirectionalLights)
  }
  if (kSpotLights > 0u) {
    VKPHONG_TILED_LOOP(kLightSpot, point_words(), words_per_tile() - point_words(), kDirectionalLights + kPointLights)
  }
  diffuse += s.kd * lit;
}
#undef VKPHONG_TILED_LOOP
#endif
