#include "scene/environment.h"

#include <cmath>

#include "util/error.h"

namespace vkphong {

EnvironmentSettings::Source parse_environment_source(const std::string& value, std::string& path) {
  if (value.empty()) fail(ErrorKind::Usage, "--environment needs FILE, neutral or none");
  if (value == "none") return EnvironmentSettings::Source::None;
  if (value == "neutral") return EnvironmentSettings::Source::Neutral;
  path = value;
  return EnvironmentSettings::Source::File;
}

std::optional<EnvironmentMap> resolve_environment(const EnvironmentSettings& settings) {
  if (settings.source == EnvironmentSettings::Source::None || settings.intensity == 0.0) return std::nullopt;
  if (!std::isfinite(settings.intensity) || settings.intensity < 0.0)
    fail(ErrorKind::Usage, "--environment-intensity must be finite and >= 0");
  if (!std::isfinite(settings.rotation)) fail(ErrorKind::Usage, "--environment-rotation must be finite");
  EnvironmentMap map = settings.source == EnvironmentSettings::Source::Neutral
                           ? neutral_environment(kNeutralEnvironmentWidth)
                           : load_environment_map(settings.path);
  return transform_environment(map, settings.rotation, settings.intensity);
}

std::string describe_environment(const EnvironmentSettings& settings) {
  switch (settings.source) {
    case EnvironmentSettings::Source::None: return "none";
    case EnvironmentSettings::Source::Neutral: return "neutral";
    case EnvironmentSettings::Source::File: return settings.path;
  }
  return "none";
}

}  // namespace vkphong
