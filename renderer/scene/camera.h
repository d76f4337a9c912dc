// Camera math in double precision, shared by the renderer (which converts the
// result to float once) and the tests (which trace the ray through a pixel).
// Conventions: glTF cameras look down local -Z with +Y up; Vulkan clip space
// has y pointing down, so row 0 of the image is the top of the view; depth is
// reversed (1 at znear, 0 at zfar or infinity) for precision at every scale.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkphong {

// The aspect (width / height) the camera was made for: a perspective camera's
// aspectRatio (0 when it has none: any), an orthographic one's xmag / ymag.
double native_aspect(const Camera& camera);
// Whether an image of width x height differs from the camera's native aspect
// by more than rounding the height to whole pixels can explain.
bool aspect_differs(const Camera& camera, int width, int height);

glm::dmat4 view_matrix(const Camera& camera);  // world to camera
// `aspect` is the image's (width / height). The vertical field of view (yfov,
// or ymag) is the camera's; the horizontal one follows the image, so a --size
// of another aspect than the camera's shows more or less at the sides and never
// stretches (an orthographic camera's half width becomes ymag x aspect).
glm::dmat4 projection_matrix(const Camera& camera, double aspect);

// The eye as a homogeneous point, for V = normalize(E.xyz - E.w P): a
// perspective camera's position with w = 1; for an orthographic camera the eye
// is at infinity, w = 0 and xyz the unit direction towards the camera (its
// local +Z), the same V at every point.
glm::dvec4 homogeneous_eye(const Camera& camera);

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};
// The ray through pixel (x, y)'s centre, (x + 0.5, y + 0.5), with y = 0 the top row.
Ray pixel_ray(const Camera& camera, int width, int height, int x, int y);

// The camera placed when the scene has none (or for --camera auto):
// perspective, yfov 45 degrees, looking at the points from the front (+Z) and
// kFramingElevation above, so a ground plane shows its top; placed so that the
// points' projection, at the image's aspect (`aspect` = width / height), is
// centred in the image and spans (1 - kFramingMargin) of its width or of its
// height, whichever is reached first, and less on the other axis: the nearest
// eye that keeps every point inside that margin. No points, or all at one
// place: a unit sphere's box around them is framed.
inline constexpr double kFramingYfov = 0.7853981633974483;       // 45 degrees
inline constexpr double kFramingElevation = 0.3490658503988659;  // 20 degrees
inline constexpr double kFramingMargin = 0.05;
Camera framing_camera(const std::vector<glm::dvec3>& points, double aspect);
// The 8 corners of a box.
Camera framing_camera(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max, double aspect);
// Every vertex of the scene's primitives (world space); of an instanced
// primitive, the corners of each instance's box (scene.h instance_box_corners).
std::vector<glm::dvec3> framing_points(const Scene& scene);
Camera framing_camera(const Scene& scene, double aspect);  // of framing_points(scene)

}  // namespace vkphong
