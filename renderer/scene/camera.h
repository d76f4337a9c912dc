// Camera math in double precision, shared by the renderer (which converts the
// result to float once) and the tests (which trace the ray through a pixel).
// Conventions: glTF cameras look down local -Z with +Y up; Vulkan clip space
// has y pointing down, so row 0 of the image is the top of the view; depth is
// reversed (1 at znear, 0 at zfar or infinity) for precision at every scale.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// glTF: a camera's aspectRatio, when given, is the aspect of its field of view;
// otherwise the viewport's.
double effective_aspect(const Camera& camera, int width, int height);

glm::dmat4 view_matrix(const Camera& camera);  // world to camera
glm::dmat4 projection_matrix(const Camera& camera, double aspect);

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};
// The ray through pixel (x, y)'s centre, (x + 0.5, y + 0.5), with y = 0 the top row.
Ray pixel_ray(const Camera& camera, int width, int height, int x, int y);

// The camera placed when the scene has none: perspective, yfov 45 degrees,
// looking at the centre of the bounds' bounding sphere from the front (+Z)
// and kFramingElevation above, so a ground plane shows its top; far enough that
// the sphere's outline fills (1 - kFramingMargin) of the shorter half-extent of
// the image (`aspect` = width / height), so the scene fits in any orientation.
inline constexpr double kFramingYfov = 0.7853981633974483;       // 45 degrees
inline constexpr double kFramingElevation = 0.3490658503988659;  // 20 degrees
inline constexpr double kFramingMargin = 0.05;
Camera framing_camera(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max, double aspect);

}  // namespace vkphong
