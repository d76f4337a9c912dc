// The colour attachments of a frame and the EXR channels each becomes.
//
// Without AOVs the beauty image is planar: single-channel attachments, R, G,
// B (and A). llvmpipe stores a 4-channel fp32 pixel of a 4x4 block by
// widening each lane's coverage mask to the pixel's four channels one lane at
// a time (~230 of the 450 x86 instructions of Gouraud's fragment shader on
// glmark2's cat); a single-channel attachment takes the mask as it is (4
// planes: 296 instructions in all, 3: 265; docs/peers.md has the frame times).
// Where alpha can only be coverage (no BLEND draw, one sample: every written
// pixel is a fragment's, alpha 1, every other one the clear's 0) there is no
// A plane: the R plane is cleared to -0.0 and a fragment writes its red with
// the sign bit clear (radiance is never negative), so the sign says whether
// the pixel was drawn. Such a frame clears the R plane (and depth) alone: every
// fragment writes R, G and B together, so the readback takes G and B where R's
// sign bit is clear and 0 elsewhere, and what they held before never shows.
// There G and B share one two-channel attachment (R32G32F, location 1; the
// shader's location 2 then meets no attachment): llvmpipe's per-block work
// is per attachment (pointers, masks, the store), and one pair costs less than
// two planes (Gouraud on glmark2's cat: 236 fragment-shader instructions against
// 265, 6 % fewer raster-thread instructions per frame; docs/peers.md).
// With --aov the beauty is one 4-channel attachment followed by the layers, in
// the order of the outputs in shaders/outputs.glsl: planes would need 10
// attachments, more than lavapipe's 8. A frame of reduced-normals keeps one
// 4-channel beauty too: its compute passes store a pixel per image store, and
// four planes cost it ~17 % (1080p, 120 -> 141 ms); its forward draws use the
// AOV builds of their shaders, whose location 0 is that attachment.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vkphong {

struct AttachmentChannels {
  const char* layer;                   // "" for the beauty image
  int components;                      // 1: a plane of one channel; 2: the G and B pair; 4: RGBA
  std::array<const char*, 4> channels; // per component; nullptr: not written to the EXR
};

inline constexpr std::array<AttachmentChannels, 4> kPlanarBeautyAttachments = {{
    {"", 1, {"R", nullptr, nullptr, nullptr}},
    {"", 1, {"G", nullptr, nullptr, nullptr}},
    {"", 1, {"B", nullptr, nullptr, nullptr}},
    {"", 1, {"A", nullptr, nullptr, nullptr}},
}};
inline constexpr std::array<AttachmentChannels, 2> kCoverageBeautyAttachments = {{
    {"", 1, {"R", nullptr, nullptr, nullptr}},  // and A from its sign bit
    {"", 2, {"G", "B", nullptr, nullptr}},
}};
inline constexpr std::array<AttachmentChannels, 7> kAovAttachments = {{
    {"", 4, {"R", "G", "B", "A"}},
    {"normal", 4, {"normal.X", "normal.Y", "normal.Z", "depth.Z"}},
    {"emission", 4, {"emission.R", "emission.G", "emission.B", nullptr}},
    {"ambient", 4, {"ambient.R", "ambient.G", "ambient.B", nullptr}},
    {"diffuse", 4, {"diffuse.R", "diffuse.G", "diffuse.B", nullptr}},
    {"specular", 4, {"specular.R", "specular.G", "specular.B", nullptr}},
    {"transmitted", 4, {"transmitted.R", "transmitted.G", "transmitted.B", nullptr}},
}};

// The attachments of a frame, as a (pointer, count) view.
struct AttachmentLayout {
  const AttachmentChannels* begin_;
  size_t size_;
  bool coverage_in_sign = false;  // no A plane: A is 1 where the R plane's sign bit is clear
  const AttachmentChannels* begin() const { return begin_; }
  const AttachmentChannels* end() const { return begin_ + size_; }
  size_t size() const { return size_; }
  const AttachmentChannels& operator[](size_t i) const { return begin_[i]; }
  int components() const {  // summed over the attachments
    int n = 0;
    for (const AttachmentChannels& a : *this) n += a.components;
    return n;
  }
};
// How a frame without AOVs holds its beauty (SceneRequirements::beauty decides).
enum class BeautyLayout {
  Planes,          // R, G, B, A planes: some draw's alpha is not its coverage (BLEND, MSAA; images past coverage_pair_fits)
  CoveragePlanes,  // the R plane and the G, B pair, A in R's sign bit
  Rgba,            // one RGBA attachment: reduced-normals' frames
};
inline AttachmentLayout frame_attachments(bool aov, BeautyLayout beauty) {
  if (aov) return {kAovAttachments.data(), kAovAttachments.size()};
  switch (beauty) {
    case BeautyLayout::Planes: return {kPlanarBeautyAttachments.data(), kPlanarBeautyAttachments.size()};
    case BeautyLayout::CoveragePlanes:
      return {kCoverageBeautyAttachments.data(), kCoverageBeautyAttachments.size(), true};
    case BeautyLayout::Rgba: break;
  }
  return {kAovAttachments.data(), 1};  // the AOV layout's beauty alone
}
// The G, B pair is twice a plane's bytes. lavapipe allocates at most 2 GiB at
// once and check_frame_memory() counts a plane as a frame's largest colour
// image (16384x16384 renders in RGBA32F planes of 1 GiB): past 1 GiB for the
// pair a frame keeps the planes (BeautyLayout::Planes: the same pixels, with an A plane).
inline bool coverage_pair_fits(uint64_t pixels, size_t bytes_per_component) {
  return pixels * 2 * bytes_per_component <= (uint64_t(1) << 30);
}

// The R plane's clear value where it carries coverage: -0.0f, as bits.
inline constexpr uint32_t kUncoveredRedBits = 0x80000000u;

// reduced-normals' G-buffer (shaders/reduced_normals_gbuffer.frag): position +
// material, normal + depth, colour + surface id; 4-channel, the frame's colour format.
inline constexpr int kReducedNormalsGBufferAttachments = 3;

}  // namespace vkphong
