#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/auto_shading_choice.h"
#include "cli/commands.h"
#include "cli/diagnostics.h"
#include "cli/output_format.h"
#include "cli/render_options.h"
#include "frame/frame_renderer.h"
#include "frame/render_target.h"
#include "image/atomic_file.h"
#include "image/exr.h"
#include "image/luminance.h"
#include "image/png.h"
#include "scene/gltf_loader.h"
#include "shading/auto_shading.h"
#include "shading/pipeline_cache.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong::cli {

const char* const kRenderHelp =
    "usage: vkphong render SCENE.gltf|SCENE.glb -o OUT.exr|OUT.png [options]\n"
    "\n"
    "Renders the scene headless with Vulkan (lavapipe by default) and writes a\n"
    "linear OpenEXR image: 32-bit float R, G, B and A (A = coverage); or, for\n"
    "-o OUT.png, only the PNG preview (as --png writes it).\n"
    "\n"
    "options:\n"
    "  -o, --output FILE     the image to write (required): the PNG preview when\n"
    "                        FILE ends in .png, else OpenEXR; another image\n"
    "                        format's extension (.jpg, .tif, ...) is refused.\n"
    "                        Written atomically with --png's (docs/robustness.md)\n"
    "  --size WxH            image size (default: 1024 wide, the height from the\n"
    "                        camera's aspectRatio, else 1024x768)\n"
    "  --shading MODEL       flat | gouraud | phong | hybrid | fast-phong |\n"
    "                        reduced-normals, for every material (default: each\n"
    "                        material's extras.shading, else phong); auto: per\n"
    "                        draw the cheapest model predicted to keep the frame's\n"
    "                        mean FLIP against Phong in fp64 within --error-budget\n"
    "  --error-budget E      with --shading auto: that budget, e.g. 0.01\n"
    "  --explain             with --shading auto: each draw's model, predicted\n"
    "                        FLIP and cost on stderr\n"
    "  --specular MODEL      phong (R.V) | blinn (N.H), for every lit material\n"
    "                        (default: the material's technique; pbr: blinn)\n"
    "  --camera N|auto       the scene's N-th camera in node-tree order (default:\n"
    "                        the first; none: one that frames the scene); auto:\n"
    "                        one that frames the scene even when it has cameras.\n"
    "                        Another --size aspect keeps the vertical field of\n"
    "                        view and widens or narrows the horizontal one\n"
    "  --scene N             the glTF scene to draw (default: the file's default)\n"
    "  --precision P         fp16 | fp32 | fp64: the lighting arithmetic's floats\n"
    "                        (default fp32; the CPU reference is always double)\n"
    "  --color-format F      rgba32f | rgba16f: what the GPU renders into (default\n"
    "                        rgba32f; rgba16f: ~3 decimal digits, a value above\n"
    "                        65504 is an error). The EXR stays float unless --half\n"
    "  --samples N           MSAA samples per pixel, averaged: 1 | 4 on lavapipe\n"
    "                        (default 1); A becomes fractional coverage at edges\n"
    "  --aov                 also write layers normal.X/Y/Z, depth.Z (distance along\n"
    "                        the view axis) and each term: emission.*, ambient.*,\n"
    "                        diffuse.*, specular.*, transmitted.* (they sum to R,G,B)\n"
    "  --gray                one channel Y (Rec. 709 luminance) instead of R,G,B,A\n"
    "  --uber                one pipeline with every term and runtime switches,\n"
    "                        instead of one specialised to the scene (to measure)\n"
    "  --half                16-bit half-float channels; values above 65504 are\n"
    "                        clamped to 65504 with a warning\n"
    "  --png FILE            also write an sRGB 8-bit preview (FILE not .exr)\n"
    "  --exposure EV         preview exposure in stops (default 0)\n"
    "  --tonemap CURVE       neutral | clamp: the preview's tone curve, after the\n"
    "                        exposure (default neutral: Khronos PBR Neutral; clamp:\n"
    "                        above 1 is white). The EXR stays linear\n"
    "  --timings             print GPU draw time and pipeline creation to stderr\n"
    "  --no-cache            neither read nor write the pipeline cache\n"
    "                        ($XDG_CACHE_HOME/vkphong, else ~/.cache/vkphong)\n"
    "  -h, --help            this text\n";

int render_command(const std::vector<std::string>& argv) {
  OptionSpec spec{{"-o", "--output", "--png", "--exposure", "--tonemap"},
                  {"--half", "--timings", "--gray", "--no-cache", "--explain", "-h", "--help"}};
  add_render_options(spec);
  Args args(argv, spec);
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "render needs exactly one scene file (see vkphong render --help)");
  const std::string scene_path = args.positionals()[0];
  auto output = args.value("-o", "--output");
  if (!output) fail(ErrorKind::Usage, "render needs -o OUT.exr (or OUT.png)");
  const OutputFormat format = output_format(*output);

  RenderSettings settings = render_settings_from(args);
  const std::optional<double> auto_budget = auto_budget_from(args);
  if (args.flag("--explain") && !auto_budget) fail(ErrorKind::Usage, "--explain needs --shading auto");
  const LoadOptions load = load_options_from(args);
  const double exposure = args.real("--exposure").value_or(0.0);
  const auto png = args.value("--png");
  if (png) check_png_name(*png);
  ToneCurve curve = ToneCurve::Neutral;
  if (auto t = args.value("--tonemap")) {
    auto parsed = parse_tone_curve(*t);
    if (!parsed) fail(ErrorKind::Usage, "--tonemap " + *t + ": expected neutral or clamp");
    curve = *parsed;
  }
  if (format == OutputFormat::PngPreview)
    for (const char* exr_only : {"--aov", "--half"})
      if (args.flag(exr_only))
        fail(ErrorKind::Usage, std::string(exr_only) + " needs an OpenEXR output; -o " + *output + " is the PNG preview");
  // Declared before any work: a bad output is refused at once, both are
  // committed together, and neither may be a file the scene is read from.
  OutputSet outputs;
  outputs.add(*output, "-o");
  if (png) outputs.add(*png, "--png");
  {
    InputSet scene_file;
    scene_file.add(scene_path);
    outputs.refuse_inputs(scene_file);
  }

  auto since_start = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  Scene scene = load_gltf(scene_path, load);
  {
    InputSet read;
    read.add(scene.source_files);  // the buffers and images too
    outputs.refuse_inputs(read);
  }
  const double loaded_ms = since_start();
  for (const auto& w : scene.warnings) warning(scene_path + ": " + w);
  std::vector<std::string> lighting_notes;
  resolve_lighting(scene, settings, &lighting_notes);
  const std::optional<AutoShading> automatic = choose_auto_shading(scene, settings, auto_budget);
  if (automatic && args.flag("--explain")) std::fputs(explain(*automatic).c_str(), stderr);

  RenderResult result;
  std::string device;
  double device_ms = 0.0;
  std::shared_ptr<const vk::ValidationLog> validation;
  {  // the device lives only this long: the layer reports leaks as it is destroyed
    vk::Context ctx;
    validation = ctx.validation_log();
    device = ctx.device_name() + " (" + ctx.driver_info() + ")";
    FrameRendererOptions options;
    if (!args.flag("--no-cache")) options.pipeline_cache_path = PipelineCache::default_path(ctx);
    FrameRenderer renderer(ctx, options);
    device_ms = since_start();
    result = renderer.render(scene, settings);
    result.notes.insert(result.notes.end(), lighting_notes.begin(), lighting_notes.end());
    for (const auto& n : result.notes) note(n);
    for (const auto& w : renderer.save_pipeline_cache()) warning(w);
  }
  validation->require_none();

  const double render_ms = since_start();
  ExrWriteOptions exr;
  exr.half = args.flag("--half");
  const bool one_model = settings.shading.has_value() && !automatic;
  exr.attributes = {{"vkphong:scene", scene_path},
                    {"vkphong:shading", one_model ? to_string(*settings.shading) : automatic ? "auto" : "per material"},
                    {"vkphong:specular", settings.specular ? to_string(*settings.specular) : "per material"},
                    {"vkphong:precision", to_string(settings.precision)},
                    {"vkphong:lights", scene.default_lights ? "default" : "scene"},
                    {"vkphong:size", std::to_string(result.image.width) + "x" + std::to_string(result.image.height)},
                    {"vkphong:version", VKPHONG_VERSION},
                    {"vkphong:device", device},
                    {"vkphong:render_ms", std::to_string(render_ms)},
                    {"vkphong:gpu_draw_ms", std::to_string(result.gpu_draw_ms)}};
  // Only when not the default, so default renders' headers stay as they were.
  if (settings.color_format != ColorFormat::Rgba32f) exr.attributes.push_back({"vkphong:color_format", to_string(settings.color_format)});
  if (settings.samples != 1) exr.attributes.push_back({"vkphong:samples", std::to_string(settings.samples)});
  if (automatic) {
    exr.attributes.push_back({"vkphong:error_budget", std::to_string(automatic->budget)});
    exr.attributes.push_back({"vkphong:auto_shading", explain(*automatic)});
  }
  if (args.flag("--gray")) result.image = to_luminance(result.image);
  ExrWriteReport report;
  if (format == OutputFormat::Exr)
    outputs.stage(*output, encode_exr(*output, result.image, exr, report));
  else
    outputs.stage(*output, encode_png_preview(*output, result.image, exposure, curve));
  if (report.clamped_to_half_max)
    warning(std::to_string(report.clamped_to_half_max) + " value(s) above the half-float range clamped to 65504 in " +
            *output);
  const double exr_ms = since_start();
  if (png) outputs.stage(*png, encode_png_preview(*png, result.image, exposure, curve));
  outputs.commit();
  if (args.flag("--timings")) {
    std::fprintf(stderr, "vkphong: %dx%d, %zu triangles, %zu lights: gpu draw %.3f ms, %d pipeline(s) in %.1f ms\n",
                 result.image.width, result.image.height, scene.triangle_count(), scene.lights.size(),
                 result.gpu_draw_ms, result.pipelines_created, result.pipeline_creation_ms);
    std::fprintf(stderr, "vkphong: ms since start: scene loaded %.1f, device ready %.1f, image read back %.1f, "
                 "exr written %.1f, png written %.1f\n", loaded_ms, device_ms, render_ms, exr_ms, since_start());
  }
  return 0;
}

}  // namespace vkphong::cli
