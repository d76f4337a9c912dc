// The shading model that draws a primitive, from the command line's choice
// and its material: the frame's draws and the requirements' pipeline list
// both ask this one function, so they cannot disagree.
#pragma once

#include <optional>

#include "scene/scene.h"

namespace vkphong {

// Which model shades a primitive: the command line's choice, else the
// material's extras.shading, else Phong; reduced-normals becomes Phong for a
// material with per-texel maps its G-buffer cannot hold, and points and lines
// are Gouraud's or else Phong's (the other models work on whole triangles:
// docs/scene-format.md).
ShadingModel shading_of(const Scene& scene, const Primitive& p, std::optional<ShadingModel> override_model);

// The model asked for, before shading_of's fallbacks: the command line's
// choice, else the material's extras.shading, else Phong.
ShadingModel requested_shading(const Material& m, std::optional<ShadingModel> override_model);

}  // namespace vkphong
