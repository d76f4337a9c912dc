// vkphong bench: the measured cost of every shading model, its
// error against a reference, sweeps, and the fitted cost model (docs/bench.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench/report.h"
#include "bench/runner.h"
#include "bench/vertex_order.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diagnostics.h"
#include "cli/render_options.h"
#include "image/atomic_file.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong::cli {

// Over 60 lines on purpose: the command's option table, data, a row per option
// (as long as its --help).
const CommandLine& bench_command_line() {
  const auto& shared = render_option_rows();
  auto as_render = [&](const char* name) { return as_for_command(row_named(shared, name), "render"); };
  static const CommandLine command{
      "bench",
      "usage: vkphong bench SCENE... [options]\n"
      "\n"
      "Draws each scene with each shading model: one prepared frame, --warmup\n"
      "frames discarded, then --frames frames timed (GPU timestamps around the\n"
      "draws; CPU submit to fence), with the exact pipeline-statistics counts and\n"
      "the error against references (per-fragment Phong in fp64 on the same mesh;\n"
      "for sphere scenes also the exact sphere, ray-traced per pixel on the CPU).\n"
      "\n"
      "SCENE: a .gltf/.glb file, or procedural: sphere[:TRIANGLES] | torus[:TRIANGLES]\n"
      "\n"
      "options:\n",
      24,
      {
          valued({"--shading"}, "LIST", Completes::Text,
                 "of flat, gouraud, phong, hybrid, fast-phong,\n"
                 "reduced-normals (default: all six)"),
          valued({"--error-budget"}, "E", Completes::Text,
                 "also --shading auto at that mean FLIP per scene, and\n"
                 "whether it held: its FLIP against Phong in fp64 <= E\n"
                 "and its GPU time <= 1.1 x the fastest model within E"),
          choice({"--specular"}, "MODEL", {"phong", "blinn"}, "phong | blinn (default: each material's)"),
          valued({"--size"}, "WxH", Completes::Text, "image size (default 1920x1080)"),
          valued({"--frames"}, "N", Completes::Text, "timed frames (default 10)"),
          valued({"--warmup"}, "N", Completes::Text, "untimed frames first (default 2)"),
          choice({"--precision"}, "P", {"fp16", "fp32", "fp64"}, "fp16 | fp32 | fp64 (default fp32)"),
          choice({"--color-format"}, "F", {"rgba32f", "rgba16f"},
                 "rgba32f | rgba16f: the colour attachment (default rgba32f)"),
          valued({"--samples"}, "N", Completes::Text, "MSAA samples per pixel, 1 | 4 on lavapipe (default 1)"),
          valued({"--lights"}, "N", Completes::Text, "point lights of procedural scenes (default 4)"),
          valued({"--time"}, "T", Completes::Text,
                 "glTF files: the pose at T seconds (default 0), as render;\n"
                 "the host time to pose it is reported per vertex"),
          choice({"--animation"}, "A", {"all", "none"},
                 "all | none, or an index or a name, as render (default:\n"
                 "the first)"),
          valued({"--sweep"}, "NAME=V1,V2..", Completes::Text,
                 "tessellation=20,...,2000000 | lights=1,...,256 |\n"
                 "size=WxH,... | samples=1,4,16,... (a rect light's samples)"),
          flag({"--no-error"}, "skip the references and the error"),
          flag({"--vertex-cache"},
               "draw procedural scenes too in the vertex-cache order: triangles in\n"
               "meshoptimizer's FIFO order, vertices renumbered by first use (glTF\n"
               "files are by default; BLEND materials keep their blending order)"),
          flag({"--no-vertex-cache"}, "draw glTF files' triangles and vertices in the file's order"),
          choice({"--render-area"}, "A", {"bounded", "whole"},
                 "bounded | whole: each frame clears and renders the\n"
                 "screen-space bounds of the scene (default) or the\n"
                 "whole image (to measure a full clear)"),
          valued({"--pipelines"}, "LIST", Completes::Text,
                 "specialised,uber: time the scene-specialised pipelines\n"
                 "and/or the --uber ones (all terms, runtime switches),\n"
                 "frames interleaved (default specialised)"),
          as_render("--environment"),
          as_render("--environment-rotation"),
          as_render("--environment-intensity"),
          valued({"--json"}, "FILE", Completes::Files, "the report as JSON (schema: docs/bench.md)"),
          valued({"--csv"}, "FILE", Completes::Files, "one row per run"),
          flag({"--quiet"}, "no progress line on stderr"),
          help_row(),
      },
      "gltf|glb"};
  return command;
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// --shading LIST: the models to measure (default: all).
void read_model_list(const Args& args, bench::BenchOptions& o) {
  if (auto s = args.value("--shading")) {
    o.models.clear();
    for (const auto& name : split(*s, ',')) {
      auto m = parse_shading_model(name);
      if (!m) fail(ErrorKind::Usage, "--shading " + name + ": expected one of " + shading_model_names());
      o.models.push_back(*m);
    }
    if (o.models.empty()) fail(ErrorKind::Usage, "--shading: empty list");
  }
}

// --sweep NAME=V1,V2,...
void read_sweep(const Args& args, bench::BenchOptions& o) {
  if (auto s = args.value("--sweep")) {
    const auto eq = s->find('=');
    if (eq == std::string::npos) fail(ErrorKind::Usage, "--sweep " + *s + ": expected NAME=V1,V2,...");
    o.sweep.name = s->substr(0, eq);
    o.sweep.values = split(s->substr(eq + 1), ',');
    if (o.sweep.name != "tessellation" && o.sweep.name != "lights" && o.sweep.name != "size" &&
        o.sweep.name != "samples")
      fail(ErrorKind::Usage, "--sweep " + o.sweep.name + ": expected tessellation, lights, size or samples");
    if (o.sweep.values.empty()) fail(ErrorKind::Usage, "--sweep " + o.sweep.name + ": no values");
  }
}

// --pipelines specialised,uber
void read_pipeline_list(const Args& args, bench::BenchOptions& o) {
  if (auto s = args.value("--pipelines")) {
    o.uber_modes.clear();
    for (const auto& name : split(*s, ',')) {
      if (name != "specialised" && name != "uber") fail(ErrorKind::Usage, "--pipelines " + name + ": expected specialised or uber");
      o.uber_modes.push_back(name == "uber");
    }
  }
}

// Every option but the output files, checked before the device is created.
bench::BenchOptions bench_options_from(const Args& args) {
  bench::BenchOptions o;
  o.scenes = args.positionals();
  if (o.scenes.empty()) fail(ErrorKind::Usage, "bench needs at least one scene (see vkphong bench --help)");
  read_model_list(args, o);
  if (auto s = args.value("--specular")) {
    o.specular = parse_specular_model(*s);
    if (!o.specular || *o.specular == SpecularModel::None)
      fail(ErrorKind::Usage, "--specular " + *s + ": expected phong or blinn");
  }
  if (auto size = args.size("--size", 16384)) std::tie(o.width, o.height) = *size;
  o.frames = args.integer("--frames", 1, 100000).value_or(o.frames);
  o.warmup = args.integer("--warmup", 0, 100000).value_or(o.warmup);
  o.lights = args.integer("--lights", 0, 256).value_or(o.lights);
  if (auto e = args.real("--error-budget")) {
    if (!(*e > 0 && *e <= 1)) fail(ErrorKind::Usage, "--error-budget: expected a mean FLIP in (0, 1]");
    if (args.flag("--no-error")) fail(ErrorKind::Usage, "--error-budget needs the error: not with --no-error");
    o.error_budget = *e;
  }
  if (auto p = args.value("--precision")) {
    auto precision = parse_precision(*p);
    if (!precision) fail(ErrorKind::Usage, "--precision " + *p + ": expected fp16, fp32 or fp64");
    o.precision = *precision;
  }
  read_target_options(args, o.color_format, o.msaa_samples);
  o.time = args.real("--time").value_or(0.0);
  // Every run and the fp64 Phong reference lit by it; its prefilter timed once (not in frame times).
  if (auto map = resolve_environment(environment_settings_from(args)))
    o.environment = std::make_shared<const EnvironmentMap>(std::move(*map));
  if (auto a = args.value("--animation")) o.animation = parse_animation_choice(*a);
  read_sweep(args, o);
  read_pipeline_list(args, o);
  o.error = !args.flag("--no-error");
  if (args.flag("--vertex-cache") && args.flag("--no-vertex-cache"))
    fail(ErrorKind::Usage, "--vertex-cache and --no-vertex-cache exclude each other");
  if (args.flag("--vertex-cache")) {
    if (!bench::vertex_cache_order_available())
      fail(ErrorKind::Usage, "--vertex-cache: this build has no meshoptimizer (install libmeshoptimizer-dev and rebuild)");
    o.vertex_cache = true;
  }
  if (args.flag("--no-vertex-cache")) o.vertex_cache = false;
  if (auto area = args.value("--render-area")) {
    if (*area != "bounded" && *area != "whole") fail(ErrorKind::Usage, "--render-area: expected bounded or whole, not " + *area);
    o.bounded_render_area = *area == "bounded";
  }
  o.progress = !args.flag("--quiet");
  // reduced-normals' compute passes write rgba32f at one sample per pixel: left
  // out of the default list (with a note unless --quiet) under the other knobs; asked for by
  // name, it is the error PreparedFrame gives.
  if (!args.value("--shading") && (o.msaa_samples > 1 || o.color_format != ColorFormat::Rgba32f)) {
    o.models.erase(std::remove(o.models.begin(), o.models.end(), ShadingModel::ReducedNormals), o.models.end());
    if (o.progress) note("reduced-normals left out: it draws rgba32f at 1 sample per pixel");
  }
  return o;
}

}  // namespace

int bench_command(const std::vector<std::string>& argv) {
  Args args(argv, option_spec(bench_command_line()));
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(help_text(bench_command_line()).c_str(), stdout);
    return 0;
  }
  const bench::BenchOptions o = bench_options_from(args);
  const auto json = args.value("--json"), csv = args.value("--csv");
  // Declared before the (long) run: refused at once if unwritable, colliding or
  // a scene file; committed together at the end.
  OutputSet outputs;
  if (json) outputs.add(*json, "--json");
  if (csv) outputs.add(*csv, "--csv");
  InputSet scene_files;
  for (const auto& s : o.scenes) {
    std::error_code ec;
    if (std::filesystem::exists(s, ec)) scene_files.add(s);  // not "sphere:2000"
  }
  outputs.refuse_inputs(scene_files);

  bench::BenchReport report;
  std::shared_ptr<const vk::ValidationLog> validation;
  {  // the device lives only this long: the layer reports leaks as it is destroyed
    vk::Context ctx;
    validation = ctx.validation_log();
    report = bench::run_bench(ctx, o);
  }
  validation->require_none();
  if (o.progress)
    for (const std::string& n : report.notes) note(n);
  InputSet read;
  read.add(report.source_files);  // the scenes' buffers and images too
  outputs.refuse_inputs(read);
  auto stage_text = [&](const std::string& file, const std::string& text) {
    outputs.stage(file, std::vector<unsigned char>(text.begin(), text.end()));
  };
  if (json) stage_text(*json, bench::to_json(report));
  if (csv) stage_text(*csv, bench::to_csv(report));
  outputs.commit();
  std::fputs(bench::to_table(report).c_str(), stdout);
  return 0;
}

}  // namespace vkphong::cli
