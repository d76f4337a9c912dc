#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "cli/args.h"
#include "cli/auto_shading_choice.h"
#include "cli/commands.h"
#include "cli/diagnostics.h"
#include "cli/frame_sequence.h"
#include "cli/output_format.h"
#include "cli/render_options.h"
#include "frame/frame_renderer.h"
#include "frame/render_target.h"
#include "image/atomic_file.h"
#include "image/exr.h"
#include "image/luminance.h"
#include "image/png.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"
#include "shading/auto_shading.h"
#include "shading/pipeline_cache.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong::cli {

// Over 60 lines on purpose: the command's option table, data, a row per option
// (as long as its --help).
const CommandLine& render_command_line() {
  const auto& shared = render_option_rows();
  auto use = [&](const char* name) { return row_named(shared, name); };
  static const CommandLine command{
      "render",
      "usage: vkphong render SCENE.gltf|SCENE.glb -o OUT.exr|OUT.png [options]\n"
      "\n"
      "Renders the scene headless with Vulkan (lavapipe by default) and writes a\n"
      "linear OpenEXR image: 32-bit float R, G, B and A (A = coverage); or, for\n"
      "-o OUT.png, only the PNG preview (as --png writes it).\n"
      "\n"
      "options:\n",
      24,
      {
          valued({"-o", "--output"}, "FILE", Completes::Files,
                 "the image to write (required): the PNG preview when\n"
                 "FILE ends in .png, else OpenEXR; another image\n"
                 "format's extension (.jpg, .tif, ...) is refused.\n"
                 "Written atomically with --png's (docs/robustness.md);\n"
                 "a template such as 'walk.{frame:04}.exr' for --times, --orbit"),
          use("--size"),
          use("--shading"),
          use("--error-budget"),
          flag({"--explain"},
               "with --shading auto: each draw's model, predicted\n"
               "FLIP and cost on stderr"),
          use("--specular"),
          use("--camera"),
          use("--scene"),
          use("--lights"),
          use("--animation"),
          use("--time"),
          valued({"--times"}, "S:E:N", Completes::Text,
                 "N frames at times S to E, evenly spaced, E included;\n"
                 "-o (and --png) then need a frame template, {frame} or\n"
                 "{frame:04}; the scene is read and the pipelines built\n"
                 "once, each frame is committed as it is done"),
          valued({"--orbit"}, "N", Completes::Text,
                 "N turntable views per time, the camera turned about\n"
                 "the vertical (+Y) axis through the scene's centre;\n"
                 "frames are numbered time by time, view by view"),
          use("--precision"),
          use("--color-format"),
          use("--samples"),
          use("--environment"),
          use("--environment-rotation"),
          use("--environment-intensity"),
          use("--aov"),
          flag({"--gray"}, "one channel Y (Rec. 709 luminance) instead of R,G,B,A"),
          use("--uber"),
          flag({"--half"},
               "16-bit half-float channels; values above 65504 are\n"
               "clamped to 65504 with a warning"),
          valued({"--png"}, "FILE", Completes::Files, "also write an sRGB 8-bit preview (FILE not .exr)"),
          valued({"--exposure"}, "EV", Completes::Text, "preview exposure in stops (default 0)"),
          choice({"--tonemap"}, "CURVE", {"neutral", "clamp"},
                 "neutral | clamp: the preview's tone curve, after the\n"
                 "exposure (default neutral: Khronos PBR Neutral; clamp:\n"
                 "above 1 is white). The EXR stays linear"),
          flag({"--timings"}, "print GPU draw time and pipeline creation to stderr"),
          flag({"--no-cache"},
               "neither read nor write the pipeline cache\n"
               "($XDG_CACHE_HOME/vkphong, else ~/.cache/vkphong)"),
          help_row(),
      },
      "gltf|glb"};
  return command;
}

namespace {

// The header attributes of one frame's EXR.
ExrWriteOptions exr_options(const Args& args, const RenderSettings& settings, const Scene& scene, const std::string& path,
                            const RenderResult& result, const std::string& device, double render_ms,
                            const std::optional<AutoShading>& automatic) {
  ExrWriteOptions exr;
  exr.half = args.flag("--half");
  const bool one_model = settings.shading.has_value() && !automatic;
  exr.attributes = {{"vkphong:scene", path},
                    {"vkphong:shading", one_model ? to_string(*settings.shading) : automatic ? "auto" : "per material"},
                    {"vkphong:specular", settings.specular ? to_string(*settings.specular) : "per material"},
                    {"vkphong:precision", to_string(settings.precision)},
                    {"vkphong:lights", scene.default_lights ? "default" : "scene"},
                    {"vkphong:environment", environment_description(args, scene)},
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
  if (!scene.pose.empty()) exr.attributes.push_back({"vkphong:pose", scene.pose});
  return exr;
}

// One frame's outputs: its EXR (and --png), declared before any frame is drawn.
struct FrameOutputs {
  std::string exr;
  std::optional<std::string> png;
  std::unique_ptr<OutputSet> set = std::make_unique<OutputSet>();
};

std::vector<FrameOutputs> declare_outputs(const std::vector<FrameSpec>& frames, const std::string& output,
                                          const std::optional<std::string>& png, const std::string& scene_path) {
  const bool sequence = frames.size() > 1;
  if (sequence && !has_frame_field(output))
    fail(ErrorKind::Usage, "-o " + output + ": " + std::to_string(frames.size()) +
                               " frames need a frame template, e.g. -o 'out.{frame:04}.exr'");
  if (sequence && png && !has_frame_field(*png))
    fail(ErrorKind::Usage, "--png " + *png + ": several frames need a frame template, e.g. --png 'out.{frame:04}.png'");
  InputSet scene_file;
  scene_file.add(scene_path);
  std::vector<FrameOutputs> out(frames.size());
  std::set<std::string> names;  // one OutputSet per frame: a name repeated across frames is refused here
  for (size_t i = 0; i < frames.size(); ++i) {
    out[i].exr = sequence ? frame_name(output, frames[i].index) : output;
    if (png) out[i].png = sequence ? frame_name(*png, frames[i].index) : *png;
    for (const std::string* name : {&out[i].exr, out[i].png ? &*out[i].png : nullptr})
      if (name && !names.insert(identify(*name).resolved + "\n" + *name).second)
        fail(ErrorKind::Usage, *name + ": two frames would write the same file");
    out[i].set->add(out[i].exr, "-o");
    if (out[i].png) out[i].set->add(*out[i].png, "--png");
    out[i].set->refuse_inputs(scene_file);
  }
  return out;
}

// The camera every frame starts from: the file's chosen one, posed with each
// frame; without one, a framing camera placed once, for the bounds of every
// frame's pose together (so the camera holds still and nothing leaves the view).
struct FrameCameras {
  std::optional<Camera> fixed;  // no file camera
  glm::dvec3 center{0.0};       // the orbit's axis passes through it
};

FrameCameras frame_cameras(const Scene& first, const GltfSource& source, const AnimationChoice& choice,
                           const std::vector<FrameSpec>& frames, const RenderSettings& settings,
                           std::vector<std::string>& notes) {
  int width = settings.width, height = settings.height;
  if (width <= 0 || height <= 0) default_image_size(first, settings.camera, width, height);
  const Camera chosen = choose_camera(first, settings.camera, width, height, &notes);  // and its note
  glm::dvec3 lo = first.bounds_min, hi = first.bounds_max;
  std::vector<glm::dvec3> points = framing_points(first);
  bool other_poses = false;
  if (!first.pose.empty())  // a static scene has one pose
    for (const FrameSpec& f : frames) {
      if (f.view != 0 || f.time == frames[0].time) continue;
      const Scene posed = source.scene_at(choice, f.time);
      lo = glm::min(lo, posed.bounds_min);
      hi = glm::max(hi, posed.bounds_max);
      const std::vector<glm::dvec3> more = framing_points(posed);
      points.insert(points.end(), more.begin(), more.end());
      other_poses = true;
    }
  FrameCameras c;
  c.center = 0.5 * (lo + hi);
  const bool framing = first.cameras.empty() || settings.camera == RenderSettings::kFramingCamera;
  // The framing camera holds still over a sequence: placed once for every frame's vertices.
  if (framing) c.fixed = other_poses ? framing_camera(points, double(width) / height) : chosen;
  return c;
}

// `scene` (one frame's pose) with the frame's camera as its only camera.
RenderSettings aim_frame(Scene& scene, const RenderSettings& settings, const FrameCameras& cameras, const FrameSpec& f) {
  RenderSettings out = settings;
  if (out.width <= 0 || out.height <= 0) default_image_size(scene, settings.camera, out.width, out.height);
  const Camera base = cameras.fixed ? *cameras.fixed : choose_camera(scene, settings.camera, out.width, out.height, nullptr);
  scene.cameras = {orbit_camera(base, cameras.center, f.view, f.views)};
  out.camera = 0;
  return out;
}

void say_pose(const Scene& scene, const std::string& path, size_t frames) {
  if (scene.animations.empty()) return;
  note(path + ": " + std::to_string(scene.animations.size()) + " animation(s); " +
       (frames > 1 ? "the frames draw " + scene.pose.substr(0, scene.pose.find(" at t = ")) + " at their times"
                   : "drawing " + scene.pose) +
       " (--animation N|NAME|all|none, --time T; default: the first animation at t = 0)");
}

// Everything the command line asks of a render, each option checked before any work.
struct RenderRequest {
  std::string scene_path, output;
  OutputFormat format;
  RenderSettings settings;
  std::optional<double> auto_budget;
  LoadOptions load;
  double exposure;
  std::optional<std::string> png;
  ToneCurve curve = ToneCurve::Neutral;
  std::vector<FrameSpec> frames;
};

RenderRequest render_request_from(const Args& args) {
  RenderRequest r;
  if (args.positionals().size() != 1) fail(ErrorKind::Usage, "render needs exactly one scene file (see vkphong render --help)");
  r.scene_path = args.positionals()[0];
  auto output = args.value("-o", "--output");
  if (!output) fail(ErrorKind::Usage, "render needs -o OUT.exr (or OUT.png)");
  r.output = *output;
  r.format = output_format(r.output);

  r.settings = render_settings_from(args);
  r.auto_budget = auto_budget_from(args);
  if (args.flag("--explain") && !r.auto_budget) fail(ErrorKind::Usage, "--explain needs --shading auto");
  r.load = load_options_from(args);
  r.exposure = args.real("--exposure").value_or(0.0);
  r.png = args.value("--png");
  if (r.png) check_png_name(*r.png);
  if (auto t = args.value("--tonemap")) {
    auto parsed = parse_tone_curve(*t);
    if (!parsed) fail(ErrorKind::Usage, "--tonemap " + *t + ": expected neutral or clamp");
    r.curve = *parsed;
  }
  if (r.format == OutputFormat::PngPreview)
    for (const char* exr_only : {"--aov", "--half"})
      if (args.flag(exr_only))
        fail(ErrorKind::Usage, std::string(exr_only) + " needs an OpenEXR output; -o " + r.output + " is the PNG preview");
  r.frames = frames_from(args);
  return r;
}

// --timings: the last frame's GPU figures, and the process's stages in ms since start.
struct StageTimes {
  double loaded, device, render, exr, png;
};

void print_timings(const RenderResult& result, const Scene& scene, const StageTimes& t, size_t frames) {
  std::fprintf(stderr, "vkphong: %dx%d, %zu triangles, %zu lights: gpu draw %.3f ms, %d pipeline(s) in %.1f ms\n",
               result.image.width, result.image.height, scene.triangle_count(), scene.lights.size(),
               result.gpu_draw_ms, result.pipelines_created, result.pipeline_creation_ms);
  std::fprintf(stderr, "vkphong: ms since start: scene loaded %.1f, device ready %.1f, image read back %.1f, "
               "exr written %.1f, png written %.1f", t.loaded, t.device, t.render, t.exr, t.png);
  if (frames > 1) std::fprintf(stderr, " (the last of %zu frames)", frames);
  std::fputc('\n', stderr);
}

}  // namespace

// Over 60 lines on purpose: one sequence whose order is the contract (outputs
// declared, the scene read, the device's scope, frame i-1 committed only after
// frame i's validation check, the last frame committed after the device is
// gone); its locals are shared by write_frame and the loop.
int render_command(const std::vector<std::string>& argv) {
  Args args(argv, option_spec(render_command_line()));
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(render_command_line()).c_str(), stdout);
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  const RenderRequest request = render_request_from(args);
  const std::string& scene_path = request.scene_path;
  const RenderSettings& settings = request.settings;
  const LoadOptions& load = request.load;
  const std::vector<FrameSpec>& frames = request.frames;
  const OutputFormat format = request.format;
  const double exposure = request.exposure;
  const ToneCurve curve = request.curve;
  // Declared before any work: a bad output is refused at once, each frame's
  // are committed together, and none may be a file the scene is read from.
  std::vector<FrameOutputs> outputs = declare_outputs(frames, request.output, request.png, scene_path);

  auto since_start = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  // The textures are decoded by their upload, before any output is written
  // (a corrupt image is still one error and no file), into the device's memory.
  LoadOptions load_for_upload = load;
  load_for_upload.decode_at_upload = true;
  GltfSource source(scene_path, load_for_upload);
  // Frame 0 takes the texels (no copy); the renderer frees them as it uploads
  // them, and later poses, without texels, draw the textures it keeps.
  Scene scene = source.take_scene_at(load.animation, frames[0].time);
  {
    InputSet read;
    read.add(scene.source_files);  // the buffers and images too
    for (const FrameOutputs& o : outputs) o.set->refuse_inputs(read);
  }
  const double loaded_ms = since_start();
  for (const auto& w : scene.warnings) warning(scene_path + ": " + w);
  say_pose(scene, scene_path, frames.size());
  std::vector<std::string> first_notes;
  const FrameCameras cameras = frame_cameras(scene, source, load.animation, frames, settings, first_notes);

  RenderResult result;
  RenderSettings frame_settings;
  std::optional<AutoShading> automatic;  // the frame's, with --shading auto
  std::string device;
  double device_ms = 0.0, render_ms = 0.0, exr_ms = 0.0;
  std::shared_ptr<const vk::ValidationLog> validation;
  // Stages and commits frame i's outputs (the last one's after the device is gone).
  auto write_frame = [&](size_t i) {
    const FrameOutputs& out = outputs[i];
    if (args.flag("--gray")) result.image = to_luminance(result.image);
    ExrWriteReport report;
    if (format == OutputFormat::Exr)
      out.set->stage(out.exr, encode_exr(out.exr, result.image,
                                         exr_options(args, frame_settings, scene, scene_path, result, device, render_ms, automatic),
                                         report));
    else
      out.set->stage(out.exr, encode_png_preview(out.exr, result.image, exposure, curve));
    if (report.clamped_to_half_max)
      warning(std::to_string(report.clamped_to_half_max) + " value(s) above the half-float range clamped to 65504 in " +
              out.exr);
    exr_ms = since_start();
    if (out.png) out.set->stage(*out.png, encode_png_preview(*out.png, result.image, exposure, curve));
    out.set->commit();
  };
  {  // the device lives only this long: the layer reports leaks as it is destroyed
    vk::Context ctx;
    validation = ctx.validation_log();
    device = ctx.device_name() + " (" + ctx.driver_info() + ")";
    FrameRendererOptions options;
    if (!args.flag("--no-cache")) options.pipeline_cache_path = PipelineCache::default_path(ctx);
    FrameRenderer renderer(ctx, options);
    renderer.take_textures(scene);
    device_ms = since_start();
    for (size_t i = 0; i < frames.size(); ++i) {
      if (i > 0) {  // frame 0's scene is the one loaded; a previous frame's outputs are committed
        validation->require_none();
        write_frame(i - 1);
        scene = source.scene_at(load.animation, frames[i].time);
      }
      frame_settings = aim_frame(scene, settings, cameras, frames[i]);
      use_scene_environment(frame_settings, scene, args);
      std::vector<std::string> lighting_notes;
      resolve_lighting(scene, frame_settings, i == 0 ? &lighting_notes : nullptr);
      automatic = choose_auto_shading(scene, frame_settings, request.auto_budget);  // per pose: it judges the geometry
      if (i == 0 && automatic && args.flag("--explain")) std::fputs(explain(*automatic).c_str(), stderr);
      result = renderer.render(scene, frame_settings);
      render_ms = since_start();
      if (i == 0) {
        for (const auto& n : first_notes) note(n);
        for (const auto& n : result.notes) note(n);
        for (const auto& n : lighting_notes) note(n);
      }
    }
    for (const auto& w : renderer.save_pipeline_cache()) warning(w);
  }
  validation->require_none();
  write_frame(frames.size() - 1);
  if (args.flag("--timings"))
    print_timings(result, scene, StageTimes{loaded_ms, device_ms, render_ms, exr_ms, since_start()}, frames.size());
  return 0;
}

}  // namespace vkphong::cli
