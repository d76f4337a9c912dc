// Which environment lights a render (docs/scene-format.md, "Environment
// light"): --environment FILE|neutral|none, --environment-rotation DEGREES
// (about +Y), --environment-intensity SCALE.
#pragma once

#include <optional>
#include <string>

#include "image/environment_map.h"

namespace vkphong {

struct EnvironmentSettings {
  enum class Source { None, Neutral, File };
  Source source = Source::None;
  std::string path;        // Source::File
  double rotation = 0.0;   // degrees about +Y
  double intensity = 1.0;  // multiplies every texel
};

// "none", "neutral" or a file path; throws Error(Usage) for an empty value.
EnvironmentSettings::Source parse_environment_source(const std::string& value, std::string& path);

// The built-in neutral studio's resolution (texels across): smooth, so small.
inline constexpr int kNeutralEnvironmentWidth = 256;

// The map the device prefilters and the reference integrates: loaded (or
// built), rotated and scaled; nothing for Source::None or intensity 0.
std::optional<EnvironmentMap> resolve_environment(const EnvironmentSettings& settings);

// "none", "neutral" or the file's path: the EXR header's vkphong:environment.
std::string describe_environment(const EnvironmentSettings& settings);

}  // namespace vkphong
