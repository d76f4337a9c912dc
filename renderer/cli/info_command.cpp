#include <cstdio>

#include "cli/args.h"
#include "cli/auto_shading_choice.h"
#include "cli/commands.h"
#include "cli/diagnostics.h"
#include "cli/render_options.h"
#include "frame/frame_renderer.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong::cli {

// Over 60 lines on purpose: the command's option table, data, a row per option
// (as long as its --help).
const CommandLine& info_command_line() {
  const auto& shared = render_option_rows();
  auto as_render = [&](const char* name) { return as_for_command(row_named(shared, name), "render"); };
  static const CommandLine command{
      "info",
      "usage: vkphong info SCENE.gltf|SCENE.glb [--json] [render options]\n"
      "\n"
      "Prints what the scene requires of the shaders: light types and counts,\n"
      "attenuation and spot models, the terms in use (specular models, Schlick,\n"
      "transmission, emission, ambient), vertex colours, double-sided materials,\n"
      "and the pipeline variants a render would build, with why; whether the\n"
      "scene's lights or vkphong's default rig apply (--lights). No Vulkan device\n"
      "is created.\n"
      "\n"
      "options:\n",
      24,
      {
          flag({"--json"}, "print JSON instead of text"),
          as_render("--shading"),
          as_render("--specular"),
          as_render("--precision"),
          as_render("--aov"),
          as_render("--uber"),
          valued({"--error-budget"}, "E", Completes::Text,
                 "with --shading auto: also each draw's model, its\n"
                 "predicted FLIP and cost (JSON: \"auto_shading\")"),
          as_render("--scene"),
          as_render("--lights"),
          as_render("--camera"),
          as_render("--size"),
          as_render("--animation"),
          as_render("--time"),
          as_render("--color-format"),
          as_render("--samples"),
          as_render("--environment"),
          as_render("--environment-rotation"),
          as_render("--environment-intensity"),
          help_row(),
      },
      "gltf|glb"};
  return command;
}

namespace {

// Each animation: its time span, channel count and what it drives, then the pose drawn.
void print_animations(const Scene& scene) {
  if (scene.animations.empty()) return;
  std::printf("animations: %zu\n", scene.animations.size());
  for (size_t i = 0; i < scene.animations.size(); ++i) {
    const AnimationSummary& a = scene.animations[i];
    std::printf("  [%zu] %s: %s to %s s (duration %s s), %zu channel(s): %s\n", i, quoted(a.name).c_str(),
                format_seconds(a.start).c_str(), format_seconds(a.end).c_str(), format_seconds(a.end - a.start).c_str(),
                a.channels, a.targets.empty() ? "nothing" : a.targets.c_str());
  }
  std::printf("pose: %s\n", scene.pose.c_str());
}

}  // namespace

int info_command(const std::vector<std::string>& argv) {
  Args args(argv, option_spec(info_command_line()));
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(info_command_line()).c_str(), stdout);
    return 0;
  }
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "info needs exactly one scene file (see vkphong info --help)");
  const std::string path = args.positionals()[0];
  RenderSettings settings = render_settings_from(args);
  Scene scene = load_gltf(path, load_options_from(args));
  use_scene_environment(settings, scene, args);
  for (const auto& w : scene.warnings) warning(path + ": " + w);
  resolve_lighting(scene, settings, nullptr);  // the lights a render would draw
  const std::optional<AutoShading> automatic = choose_auto_shading(scene, settings, auto_budget_from(args));
  const SceneRequirements r = analyse(scene, settings);
  if (args.flag("--json")) {
    std::string text = to_json(r, scene);
    if (automatic) {
      nlohmann::json j = nlohmann::json::parse(text);
      j["auto_shading"] = auto_shading_json(*automatic);
      text = j.dump(2) + "\n";
    }
    std::fputs(text.c_str(), stdout);
  } else {
    std::printf("%s: %zu vertices, %zu triangles, %zu materials\n", path.c_str(), scene.vertex_count(),
                scene.triangle_count(), scene.materials.size());
    const size_t lines = scene.count_of(Topology::Lines), points = scene.count_of(Topology::Points);
    if (lines || points) std::printf("also drawn: %zu lines, %zu points\n", lines, points);
    if (scene.instance_count())
      std::printf("EXT_mesh_gpu_instancing: %zu primitive(s), %zu instances, one instanced draw each\n",
                  scene.instanced_primitive_count(), scene.instance_count());
    std::fputs(describe(r).c_str(), stdout);
    if (automatic) std::fputs(explain(*automatic).c_str(), stdout);
    print_animations(scene);
  }
  return 0;
}

}  // namespace vkphong::cli
