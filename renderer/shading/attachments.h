// The colour attachments of a frame and the EXR channels each becomes. The
// beauty attachment is always there; the --aov ones follow in this order,
// which is also the order of the outputs in shaders/outputs.glsl.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vkphong {

struct AttachmentChannels {
  const char* layer;                   // "" for the beauty image
  std::array<const char*, 4> channels; // nullptr: the component is not written to the EXR
};

inline const std::array<AttachmentChannels, 7> kAttachments = {{
    {"", {"R", "G", "B", "A"}},
    {"normal", {"normal.X", "normal.Y", "normal.Z", "depth.Z"}},
    {"emission", {"emission.R", "emission.G", "emission.B", nullptr}},
    {"ambient", {"ambient.R", "ambient.G", "ambient.B", nullptr}},
    {"diffuse", {"diffuse.R", "diffuse.G", "diffuse.B", nullptr}},
    {"specular", {"specular.R", "specular.G", "specular.B", nullptr}},
    {"transmitted", {"transmitted.R", "transmitted.G", "transmitted.B", nullptr}},
}};
inline constexpr int kBeautyAttachmentCount = 1;
inline constexpr int kAovAttachmentCount = 7;
// reduced-normals' G-buffer (shaders/reduced_normals_gbuffer.frag): position +
// material, normal + depth, colour + surface id; the frame's colour format.
inline constexpr int kReducedNormalsGBufferAttachments = 3;

}  // namespace vkphong
