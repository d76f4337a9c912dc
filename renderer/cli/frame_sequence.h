// render's many frames in one process: the times (--time T, or
// --times START:END:COUNT) times the turntable views (--orbit N), and the
// output names a frame template ("walk.{frame:04}.exr") gives each frame.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cli/args.h"
#include "scene/scene.h"

namespace vkphong::cli {

struct FrameSpec {
  int index = 0;       // the {frame} number: time-major, then view
  double time = 0.0;   // seconds
  int view = 0;        // 0 .. views - 1
  int views = 1;       // --orbit N (1: no orbit)
};

// --times START:END:COUNT (COUNT >= 1 times, START and END included, evenly
// spaced; COUNT 1: START), else --time T (default 0); times --orbit N views.
std::vector<FrameSpec> frames_from(const Args& args);

// Whether `pattern` has a {frame} or {frame:0W} field.
bool has_frame_field(const std::string& pattern);
// `pattern` with its {frame} fields replaced by `frame` ({frame:04}: zero-padded to 4).
std::string frame_name(const std::string& pattern, int frame);

// `camera` turned by 360 * view / views degrees about the vertical (+Y) line through `center`.
Camera orbit_camera(const Camera& camera, const glm::dvec3& center, int view, int views);

}  // namespace vkphong::cli
