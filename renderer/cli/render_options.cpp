#include "cli/render_options.h"

#include "frame/render_target.h"
#include "scene/environment.h"
#include "scene/shading_models.h"
#include "util/error.h"

namespace vkphong::cli {

namespace {

std::vector<std::string> shading_words() {
  std::vector<std::string> words;
  for (const ShadingModelInfo& m : kShadingModels) words.push_back(m.name);
  words.push_back("auto");
  return words;
}

}  // namespace

// Over 60 lines on purpose: the rows render shares with bench (and regress), data.
const std::vector<Option>& render_option_rows() {
  static const std::vector<Option> rows = {
      valued({"--size"}, "WxH", Completes::Text,
             "image size (default: 1024 wide, the height from the\n"
             "camera's aspectRatio, else 1024x768)"),
      choice({"--shading"}, "MODEL", shading_words(),
             "flat | gouraud | phong | hybrid | fast-phong |\n"
             "reduced-normals, for every material (default: each\n"
             "material's extras.shading, else phong); auto: per\n"
             "draw the cheapest model predicted to keep the frame's\n"
             "mean FLIP against Phong in fp64 within --error-budget"),
      valued({"--error-budget"}, "E", Completes::Text, "with --shading auto: that budget, e.g. 0.01"),
      choice({"--specular"}, "MODEL", {"phong", "blinn"},
             "phong (R.V) | blinn (N.H), for every lit material\n"
             "(default: the material's technique; pbr: blinn)"),
      valued({"--camera"}, "N|auto", Completes::Text,
             "the scene's N-th camera in node-tree order (default:\n"
             "the first; none: one that frames the scene); auto:\n"
             "one that frames the scene even when it has cameras.\n"
             "Another --size aspect keeps the vertical field of\n"
             "view and widens or narrows the horizontal one"),
      valued({"--scene"}, "N", Completes::Text, "the glTF scene to draw (default: the file's default)"),
      choice({"--animation"}, "A", {"all", "none"},
             "all | none, or an index or a name: the animations\n"
             "that pose the scene (default: the first, as glTF\n"
             "viewers show a still; none: the rest pose), said on\n"
             "stderr when the file has animations"),
      valued({"--time"}, "T", Completes::Text,
             "the pose at T seconds (default 0; before the first key\n"
             "and after the last, the keys' values hold)"),
      choice({"--lights"}, "L", {"auto", "scene", "default"},
             "auto | scene | default: the file's lights, or without\n"
             "lights and extras.ambient vkphong's default rig (default\n"
             "auto); scene: the file's only; default: the rig instead"),
      choice({"--precision"}, "P", {"fp16", "fp32", "fp64"},
             "fp16 | fp32 | fp64: the lighting arithmetic's floats\n"
             "(default fp32; the CPU reference is always double)"),
      choice({"--color-format"}, "F", {"rgba32f", "rgba16f"},
             "rgba32f | rgba16f: what the GPU renders into (default\n"
             "rgba32f; rgba16f: ~3 decimal digits, a value above\n"
             "65504 is an error). The EXR stays float unless --half"),
      valued({"--samples"}, "N", Completes::Text,
             "MSAA samples per pixel, averaged: 1 | 4 on lavapipe\n"
             "(default 1); A becomes fractional coverage at edges"),
      valued({"--environment"}, "E", Completes::Files,
             "neutral | none, or an equirectangular .exr or .hdr\n"
             "FILE: light from every direction (neutral: a built-in\n"
             "studio); default: the file's EXT_lights_image_based\n"
             "light if it has one, else none"),
      valued({"--environment-rotation"}, "DEG", Completes::Text, "turn the environment about +Y (default 0)"),
      valued({"--environment-intensity"}, "S", Completes::Text, "multiply the environment (default 1)"),
      flag({"--aov"},
           "also write layers normal.X/Y/Z, depth.Z (distance along\n"
           "the view axis) and each term: emission.*, ambient.*,\n"
           "diffuse.*, specular.*, transmitted.*, and with an\n"
           "environment environment_diffuse.*,\n"
           "environment_specular.* (a second frame). They sum\n"
           "to R,G,B"),
      flag({"--uber"},
           "one pipeline with every term and runtime switches,\n"
           "instead of one specialised to the scene (to measure)"),
  };
  return rows;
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
