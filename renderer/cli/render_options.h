// The options that say what to render, shared by the subcommands that render
// or analyse a scene (render, info), so they parse and mean the same.
#pragma once

#include <optional>
#include <set>
#include <string>

#include "cli/args.h"
#include "frame/render_settings.h"
#include "scene/gltf_loader.h"

namespace vkphong::cli {

// --size --shading --specular --camera --scene --precision --color-format --samples --lights
// (with a value), --aov --uber (flags).
void add_render_options(OptionSpec& spec);
RenderSettings render_settings_from(const Args& args);
// --color-format rgba32f|rgba16f and --samples N (MSAA; a power of two here,
// what the device supports is checked when the frame is prepared). Also bench's.
void read_target_options(const Args& args, ColorFormat& color_format, int& samples);
LoadOptions load_options_from(const Args& args);
// --shading auto --error-budget E: E (> 0, <= 1); nullopt without "auto".
// --error-budget without --shading auto, or auto without a budget: Error(Usage).
std::optional<double> auto_budget_from(const Args& args);

}  // namespace vkphong::cli
