// Phong's light loop past the baked light count, over the lights that matter
// to the fragment's screen tile (renderer/frame/light_tiles.h culls them on the
// host, with the error bound of docs/lighting.md, "Many lights"). Included by
// lighting.glsl after accumulate() when the including stage defines
// VKPHONG_TILED_LIGHTS (phong_fragment.glsl); used where kTiledLights is set.
//
// Why this shape: lavapipe compiles every memory load in a fragment shader into
// an 8-lane gather (~18 instructions a dword), so a loop over lights read by
// index pays ~6 gathers a point light. Here a subgroup (on lavapipe the 8 lanes
// of a 4x2 pixel half of a 4x4 block, always inside one 16-pixel tile) walks
// one list: each lane loads one dword of the light and a constant-index
// shuffle hands it to all, 2 gathers a point light, 3 a spot (kLaneLoads); the
// tile's bits are read once per fragment. Measured: the arithmetic, ~250
// instructions a light per 8 fragments, not the gathers, is what a light costs
// (docs/performance.md, "Many lights").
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

// The list's lights of one type (its words [first_word, first_word + words)),
// light index `first` + bit; the bit count is the same on every lane, so each
// loop ends for all lanes at once. A word's lights are walked twice: first
// every term but the highlight, noting where a lane's highlight cosine is
// above the light's skip cosine (Light.position.w of this buffer: below it the
// highlight is bounded by the frame's error share, docs/lighting.md, "Many
// lights"); then the highlights of the lights some lane noted. With lane loads
// the noted bits are shared by the subgroup's lanes; elsewhere every light's
// highlight is evaluated.
#define VKPHONG_TILED_LOOP(type, first_word, words, first)                                      \
  for (uint w = 0u; w < (words); ++w) {                                                          \
    uint bits = tile_word(list, (first_word) + w), rest = bits, noted = 0u;                      \
    while (rest != 0u) {                                                                         \
      uint bit = uint(findLSB(rest));                                                            \
      rest &= rest - 1u;                                                                         \
      Light l = tiled_light((first) + 32u * w + bit, type);                                       \
      LightSample ls = light_sample(l, type, s);                                                 \
      diffuse += ls.w * s.kd * max(ls.n_dot_l, real(0));                                         \
      if ((kUber || kTransmission) && s.transmits) transmitted += transmission_term(s, ls);      \
      bool seen = has_highlight(s, ls) &&                                                        \
                  highlight_cosine(s.specular_model, s.N, ls.L, s.V) > real(l.position.w);       \
      noted |= seen ? 1u << bit : 0u;                                                            \
    }                                                                                            \
    rest = kLaneLoads ? lanes_or(noted) & bits : bits;                                           \
    while ((kUber || kSpecular) && rest != 0u) {                                                 \
      uint bit = uint(findLSB(rest));                                                            \
      rest &= rest - 1u;                                                                         \
      LightSample ls = light_sample(tiled_light((first) + 32u * w + bit, type), type, s);          \
      if (has_highlight(s, ls)) specular += highlight_term(s, ls);                               \
    }                                                                                            \
  }

// Every light of the list, type by type in the buffer's order (the order the
// untiled loops add them in); directional lights are never culled.
void accumulate_tiled(Surface s, inout real3 diffuse, inout real3 specular, inout real3 transmitted) {
  for (uint i = 0u; i < kDirectionalLights; ++i)
    accumulate(tiled_light(i, kLightDirectional), kLightDirectional, s, diffuse, specular, transmitted);
  uint list = tile_list();
  // A loop runs its body at least once on lavapipe (its exit is a mask), so
  // a type without lights has no loop at all (the condition is a constant).
  if (kPointLights > 0u) {
    VKPHONG_TILED_LOOP(kLightPoint, 0u, point_words(), kDirectionalLights)
  }
  if (kSpotLights > 0u) {
    VKPHONG_TILED_LOOP(kLightSpot, point_words(), words_per_tile() - point_words(), kDirectionalLights + kPointLights)
  }
}
#undef VKPHONG_TILED_LOOP
#endif
