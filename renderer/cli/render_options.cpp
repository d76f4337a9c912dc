#include "cli/render_options.h"

#include "frame/render_target.h"
#include "scene/environment.h"
#include "util/error.h"

namespace vkphong::cli {

void add_render_options(OptionSpec& spec) {
  spec.with_value.insert(
      {"--size", "--shading", "--specular", "--camera", "--scene", "--precision", "--color-format", "--samples", "--lights",
       "--error-budget", "--environment", "--environment-rotation", "--environment-intensity"});
  spec.with_value.insert({"--animation", "--time"});  // the pose (load_options_from)
  spec.flags.insert({"--aov", "--uber"});
}

RenderSettings render_settings_from(const Args& args) {
  RenderSettings settings;
  if (auto size = args.size("--size", 16384)) std::tie(settings.width, settings.height) = *size;
  if (auto s = args.value("--shading"); s && *s != "auto") {
    settings.shading = parse_shading_model(*s);
    if (!settings.shading) fail(ErrorKind::Usage, "--shading " + *s + ": expected one of " + shading_model_names());
  }
  if (auto s = args.value("--specular")) {
    settings.specular = parse_specular_model(*s);
    if (!settings.specular) fail(ErrorKind::Usage, "--specular " + *s + ": expected phong or blinn");
  }
  if (args.value("--camera") == std::optional<std::string>("auto"))
    settings.camera = RenderSettings::kFramingCamera;
  else
    settings.camera = args.integer("--camera", 0, 1 << 20).value_or(RenderSettings::kFirstCamera);
  if (auto p = args.value("--precision")) {
    auto precision = parse_precision(*p);
    if (!precision) fail(ErrorKind::Usage, "--precision " + *p + ": expected fp16, fp32 or fp64");
    settings.precision = *precision;
  }
  if (auto l = args.value("--lights")) {
    auto mode = parse_lights_mode(*l);
    if (!mode) fail(ErrorKind::Usage, "--lights " + *l + ": expected auto, scene or default");
    settings.lights = *mode;
  }
  EnvironmentSettings environment = environment_settings_from(args);
  if (auto map = resolve_environment(environment)) settings.environment = std::make_shared<const EnvironmentMap>(std::move(*map));
  settings.aov = args.flag("--aov");
  settings.uber = args.flag("--uber");
  read_target_options(args, settings.color_format, settings.samples);
  return settings;
}

void use_scene_environment(RenderSettings& settings, const Scene& scene, const Args& args) {
  if (args.value("--environment") || !scene.environment) return;  // the option wins, none included
  const EnvironmentSettings e = environment_settings_from(args);
  if (e.intensity == 0.0) return;
  settings.environment = e.rotation == 0.0 && e.intensity == 1.0
                             ? scene.environment
                             : std::make_shared<const EnvironmentMap>(transform_environment(*scene.environment, e.rotation, e.intensity));
}

std::string environment_description(const Args& args, const Scene& scene) {
  if (args.value("--environment") || !scene.environment) return describe_environment(environment_settings_from(args));
  return "EXT_lights_image_based lights[" + std::to_string(scene.environment_light) + "]";
}

EnvironmentSettings environment_settings_from(const Args& args) {
  EnvironmentSettings e;
  if (auto v = args.value("--environment")) e.source = parse_environment_source(*v, e.path);
  e.rotation = args.real("--environment-rotation").value_or(0.0);
  e.intensity = args.real("--environment-intensity").value_or(1.0);
  return e;
}

void read_target_options(const Args& args, ColorFormat& color_format, int& samples) {
  if (auto f = args.value("--color-format")) {
    auto format = parse_color_format(*f);
    if (!format) fail(ErrorKind::Usage, "--color-format " + *f + ": expected rgba32f or rgba16f");
    color_format = *format;
  }
  if (auto n = args.integer("--samples", 1, 64)) {
    if (*n & (*n - 1)) fail(ErrorKind::Usage, "--samples " + std::to_string(*n) + ": expected a power of two (1, 4, ...)");
    samples = *n;
  }
}

std::optional<double> auto_budget_from(const Args& args) {
  const bool automatic = args.value("--shading") == std::optional<std::string>("auto");
  const auto budget = args.real("--error-budget");
  if (!automatic) {
    if (budget) fail(ErrorKind::Usage, "--error-budget needs --shading auto");
    return std::nullopt;
  }
  if (!budget) fail(ErrorKind::Usage, "--shading auto needs --error-budget E (the frame's mean FLIP, e.g. 0.01)");
  if (!(*budget > 0 && *budget <= 1)) fail(ErrorKind::Usage, "--error-budget: expected a mean FLIP in (0, 1]");
  return budget;
}

LoadOptions load_options_from(const Args& args) {
  LoadOptions load;
  load.scene = args.integer("--scene", 0, 1 << 20).value_or(-1);
  if (auto a = args.value("--animation")) load.animation = parse_animation_choice(*a);
  if (auto t = args.real("--time")) load.time = *t;
  return load;
}

}  // namespace vkphong::cli
