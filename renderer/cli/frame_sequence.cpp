#include "cli/frame_sequence.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "util/error.h"
#include "util/math_constants.h"

namespace vkphong::cli {
namespace {

// The frame field at pattern[at], if one starts there: "{frame}" (width 0) or
// "{frame:N}" / "{frame:0N}" (zero-padded to N digits, 1-9). Returns its length, 0 if none.
// (A scanner, not std::regex: this is all the grammar there is.)
size_t frame_field_at(const std::string& pattern, size_t at, size_t* width) {
  static const std::string head = "{frame";
  if (pattern.compare(at, head.size(), head) != 0) return 0;
  size_t i = at + head.size();
  *width = 0;
  if (i < pattern.size() && pattern[i] == '}') return i + 1 - at;
  if (i >= pattern.size() || pattern[i] != ':') return 0;
  ++i;
  if (i < pattern.size() && pattern[i] == '0') ++i;
  if (i + 1 >= pattern.size() || pattern[i] < '1' || pattern[i] > '9' || pattern[i + 1] != '}') return 0;
  *width = size_t(pattern[i] - '0');
  return i + 2 - at;
}

// START:END:COUNT split at its two colons (each part non-empty, COUNT 1-6 digits).
bool split_range(const std::string& range, std::string* start, std::string* end, std::string* count) {
  const size_t a = range.find(':');
  const size_t b = a == std::string::npos ? a : range.find(':', a + 1);
  if (b == std::string::npos || range.find(':', b + 1) != std::string::npos) return false;
  *start = range.substr(0, a);
  *end = range.substr(a + 1, b - a - 1);
  *count = range.substr(b + 1);
  const bool digits = !count->empty() && count->size() <= 6 &&
                      count->find_first_not_of("0123456789") == std::string::npos;
  return !start->empty() && !end->empty() && digits;
}

double finite_time(const std::string& text, const std::string& option) {
  size_t used = 0;
  double t = 0.0;
  try {
    t = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(t))
    fail(ErrorKind::Usage, option + ": expected a number of seconds, found \"" + text + "\"");
  return t;
}

std::vector<double> times_from(const Args& args) {
  const auto range = args.value("--times");
  if (!range) return {args.real("--time").value_or(0.0)};
  if (args.value("--time")) fail(ErrorKind::Usage, "--time and --times: give one");
  std::string start_text, end_text, count_text;
  if (!split_range(*range, &start_text, &end_text, &count_text))
    fail(ErrorKind::Usage, "--times " + *range + ": expected START:END:COUNT (seconds, seconds, frames), e.g. 0:2:50");
  const double start = finite_time(start_text, "--times START"), end = finite_time(end_text, "--times END");
  const int count = std::stoi(count_text);
  if (count < 1 || count > 100000) fail(ErrorKind::Usage, "--times " + *range + ": COUNT must be 1 to 100000");
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(count == 1 ? start : start + (end - start) * i / (count - 1));
  return times;
}

}  // namespace

std::vector<FrameSpec> frames_from(const Args& args) {
  const std::vector<double> times = times_from(args);
  const int views = args.integer("--orbit", 1, 100000).value_or(1);
  std::vector<FrameSpec> out;
  for (double t : times)
    for (int v = 0; v < views; ++v) out.push_back({int(out.size()), t, v, views});
  if (out.size() > 100000) fail(ErrorKind::Usage, "--times with --orbit: more than 100000 frames");
  return out;
}

bool has_frame_field(const std::string& pattern) {
  size_t width = 0;
  for (size_t i = 0; i < pattern.size(); ++i)
    if (frame_field_at(pattern, i, &width) > 0) return true;
  return false;
}

std::string frame_name(const std::string& pattern, int frame) {
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    size_t width = 0;
    const size_t length = frame_field_at(pattern, i, &width);
    if (length == 0) {
      out += pattern[i++];
      continue;
    }
    std::string digits = std::to_string(frame);
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    out += digits;
    i += length;
  }
  return out;
}

Camera orbit_camera(const Camera& camera, const glm::dvec3& center, int view, int views) {
  if (views <= 1 || view == 0) return camera;
  const double angle = 2.0 * kPi * view / views;
  const glm::dmat4 turn = glm::translate(glm::dmat4(1.0), center) *
                          glm::rotate(glm::dmat4(1.0), angle, glm::dvec3(0.0, 1.0, 0.0)) *
                          glm::translate(glm::dmat4(1.0), -center);
  Camera out = camera;
  out.camera_to_world = turn * camera.camera_to_world;
  return out;
}

}  // namespace vkphong::cli
