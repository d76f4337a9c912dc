// The options that say what to render, shared by the subcommands that render
// or analyse a scene (render, info), so they parse and mean the same.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "cli/args.h"
#include "cli/option_table.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"
#include "shading/render_settings.h"

namespace vkphong::cli {

// The rows of the options render and info share (--size --shading --specular
// --camera --scene --precision --color-format --samples --lights --error-budget
// --environment* --animation --time --aov --uber), read by the functions below;
// each command lists the ones it takes (row_named) in its own table.
const std::vector<Option>& render_option_rows();
RenderSettings render_settings_from(const Args& args);
// --environment, --environment-rotation, --environment-intensity (scene/environment.h).
EnvironmentSettings environment_settings_from(const Args& args);
// --color-format rgba32f|rgba16f and --samples N (MSAA; a power of two here,
// what the device supports is checked when the frame is prepared). Also bench's.
void read_target_options(const Args& args, ColorFormat& color_format, int& samples);
// --scene N, and the pose: --animation N|NAME|all|none, --time T (seconds).
LoadOptions load_options_from(const Args& args);
// --shading auto --error-budget E: E (> 0, <= 1); nullopt without "auto".
// --error-budget without --shading auto, or auto without a budget: Error(Usage).
std::optional<double> auto_budget_from(const Args& args);

}  // namespace vkphong::cli
