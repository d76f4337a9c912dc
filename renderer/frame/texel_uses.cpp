#include "frame/texel_uses.h"

namespace vkphong {
namespace {

// The channels, as bits (1 = R, 2 = G, 4 = B, 8 = A), the shaders read of slot `s` of `m`.
uint8_t channels_read(const Material& m, MapSlot s) {
  if (s == MapSlot::Occlusion) return 1;
  if (s == MapSlot::Params && m.texel_model == TexelModel::MetallicRoughness) return 2 | 4;
  return 15;
}

TexelUse use_of(uint8_t channels, bool srgb) {
  if (channels == 0) return TexelUse::None;
  if (srgb) return TexelUse::All;
  if (channels == 1) return TexelUse::Red;
  if ((channels & ~uint8_t(2 | 4)) == 0) return TexelUse::GreenBlue;
  return TexelUse::All;
}

}  // namespace

std::vector<TexelUse> texel_uses(const Scene& scene) {
  std::vector<uint8_t> channels(scene.textures.size(), 0);
  for (const Material& m : scene.materials)
    for (int s = 0; s < kMapSlotCount; ++s) {
      const int t = m.maps[s].texture;
      if (t >= 0 && size_t(t) < channels.size()) channels[size_t(t)] |= channels_read(m, MapSlot(s));
    }
  std::vector<TexelUse> uses;
  for (size_t i = 0; i < channels.size(); ++i) uses.push_back(use_of(channels[i], scene.textures[i].srgb));
  return uses;
}

}  // namespace vkphong
