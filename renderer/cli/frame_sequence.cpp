#include "cli/frame_sequence.h"

#include <cmath>
#include <regex>

#include <glm/gtc/matrix_transform.hpp>

#include "util/error.h"

namespace vkphong::cli {
namespace {

const std::regex& frame_field() {
  static const std::regex field(R"(\{frame(?::0?([1-9]))?\})");
  return field;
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
  std::smatch m;
  static const std::regex spec(R"(^([^:]+):([^:]+):([0-9]{1,6})$)");
  if (!std::regex_match(*range, m, spec))
    fail(ErrorKind::Usage, "--times " + *range + ": expected START:END:COUNT (seconds, seconds, frames), e.g. 0:2:50");
  const double start = finite_time(m[1].str(), "--times START"), end = finite_time(m[2].str(), "--times END");
  const int count = std::stoi(m[3].str());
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

bool has_frame_field(const std::string& pattern) { return std::regex_search(pattern, frame_field()); }

std::string frame_name(const std::string& pattern, int frame) {
  std::string out;
  auto begin = pattern.cbegin();
  for (std::sregex_iterator it(pattern.begin(), pattern.end(), frame_field()), end; it != end; ++it) {
    out.append(begin, (*it)[0].first);
    std::string digits = std::to_string(frame);
    const size_t width = (*it)[1].matched ? size_t(std::stoi((*it)[1].str())) : 0;
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    out += digits;
    begin = (*it)[0].second;
  }
  out.append(begin, pattern.cend());
  return out;
}

Camera orbit_camera(const Camera& camera, const glm::dvec3& center, int view, int views) {
  if (views <= 1 || view == 0) return camera;
  const double angle = 2.0 * 3.14159265358979323846 * view / views;
  const glm::dmat4 turn = glm::translate(glm::dmat4(1.0), center) *
                          glm::rotate(glm::dmat4(1.0), angle, glm::dvec3(0.0, 1.0, 0.0)) *
                          glm::translate(glm::dmat4(1.0), -center);
  Camera out = camera;
  out.camera_to_world = turn * camera.camera_to_world;
  return out;
}

}  // namespace vkphong::cli
