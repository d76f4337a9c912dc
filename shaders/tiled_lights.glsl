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
Light tiled_light(uint i) {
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

// The list's lights of one type (its words [first_word, first_word + words)),
// light index `first` + bit; the bit count is the same on every lane, so each
// loop ends for all lanes at once.
#define VKPHONG_TILED_LOOP(type, first_word, words, first)                                \
  for (uint w = 0u; w < (words); ++w) {                                                    \
    uint bits = tile_word(list, (first_word) + w);                                        \
    while (bits != 0u) {                                                                   \
      uint i = (first) + 32u * w + uint(findLSB(bits));                                    \
      bits &= bits - 1u;                                                                   \
      accumulate(tiled_light(i), type, s, diffuse, specular, transmitted);                 \
    }                                                                                      \
  }

// Every light of the list, type by type in the buffer's order (the order the
// untiled loops add them in); directional lights are never culled.
void accumulate_tiled(Surface s, inout real3 diffuse, inout real3 specular, inout real3 transmitted) {
  for (uint i = 0u; i < kDirectionalLights; ++i)
    accumulate(tiled_light(i), kLightDirectional, s, diffuse, specular, transmitted);
  uint list = tile_list();
  VKPHONG_TILED_LOOP(kLightPoint, 0u, point_words(), kDirectionalLights)
  VKPHONG_TILED_LOOP(kLightSpot, point_words(), words_per_tile() - point_words(), kDirectionalLights + kPointLights)
}
#undef VKPHONG_TILED_LOOP
#endif
