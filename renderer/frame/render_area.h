// The rectangle of the image a frame can change: the screen-space bounds of
// what it draws. Each frame clears and renders only this (render area and
// scissor); the rest of the attachments is cleared once, when the frame is
// prepared, since the bench draws the same frame many times (issue 15).
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "scene/scene.h"

namespace vkphong {

// The pixels whose centres the scene's triangles can cover under `view_proj`
// (world to clip, Vulkan conventions) in a width x height viewport, with a
// one-pixel margin for rounding. The whole image when a vertex is at or behind
// the eye (clipping can then reach any edge) or not finite. Nothing visible: a
// 1x1 area at the origin, so the draws still run (their vertex work is part of
// the frame) and a render area is never empty.
VkRect2D drawn_bounds(const Scene& scene, const glm::mat4& view_proj, int width, int height);

inline bool covers(const VkRect2D& area, int width, int height) {
  return area.offset.x == 0 && area.offset.y == 0 && area.extent.width == uint32_t(width) &&
         area.extent.height == uint32_t(height);
}

}  // namespace vkphong
