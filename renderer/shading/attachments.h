// The colour attachments of a frame and the EXR channels each becomes.
//
// Without AOVs the beauty image is planar: four single-channel attachments,
// R, G, B and A. llvmpipe stores a 4-channel fp32 pixel of a 4x4 block by
// widening each lane's coverage mask to the pixel's four channels one lane at
// a time (~230 of the 450 x86 instructions of Gouraud's fragment shader on
// glmark2's cat); a single-channel attachment takes the mask as it is (4
// planes: 296 instructions in all; docs/peers.md has the frame times).
// With --aov the beauty is one 4-channel attachment followed by the layers, in
// the order of the outputs in shaders/outputs.glsl: planes would need 10
// attachments, more than lavapipe's 8.
#pragma once

#include <array>
#include <cstddef>

namespace vkphong {

struct AttachmentChannels {
  const char* layer;                   // "" for the beauty image
  int components;                      // 1: a plane of one channel; 4: RGBA
  std::array<const char*, 4> channels; // per component; nullptr: not written to the EXR
};

inline constexpr std::array<AttachmentChannels, 4> kPlanarBeautyAttachments = {{
    {"", 1, {"R", nullptr, nullptr, nullptr}},
    {"", 1, {"G", nullptr, nullptr, nullptr}},
    {"", 1, {"B", nullptr, nullptr, nullptr}},
    {"", 1, {"A", nullptr, nullptr, nullptr}},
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

// The attachments of a frame with or without AOVs, as a (pointer, count) view.
struct AttachmentLayout {
  const AttachmentChannels* begin_;
  size_t size_;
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
inline AttachmentLayout frame_attachments(bool aov) {
  return aov ? AttachmentLayout{kAovAttachments.data(), kAovAttachments.size()}
             : AttachmentLayout{kPlanarBeautyAttachments.data(), kPlanarBeautyAttachments.size()};
}

// reduced-normals' G-buffer (shaders/reduced_normals_gbuffer.frag): position +
// material, normal + depth, colour + surface id; 4-channel, the frame's colour format.
inline constexpr int kReducedNormalsGBufferAttachments = 3;

}  // namespace vkphong
