// --shading auto --error-budget E for the subcommands that take render
// options (render, info): the decision for the camera and size the render
// would use, applied to the scene, and its description as JSON.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "shading/auto_shading.h"
#include "shading/render_settings.h"

namespace vkphong::cli {

// nullopt without a budget; else decides, gives each primitive its model
// (and `settings` that model as --shading when every draw got the same one:
// one pipeline) and returns the decision.
std::optional<AutoShading> choose_auto_shading(Scene& scene, RenderSettings& settings, std::optional<double> budget);

nlohmann::json auto_shading_json(const AutoShading& d);

}  // namespace vkphong::cli
