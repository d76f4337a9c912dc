// vkphong bench: the measured cost of every shading model, its
// error against a reference, sweeps, and the fitted cost model (docs/bench.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bench/report.h"
#include "bench/runner.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/diagnostics.h"
#include "cli/render_options.h"
#include "image/atomic_file.h"
#include "scene/environment.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong::cli {

const char* const kBenchHelp =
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
    "options:\n"
    "  --shading LIST        of flat, gouraud, phong, hybrid, fast-phong,\n"
    "                        reduced-normals (default: all six)\n"
    "  --error-budget E      also --shading auto at that mean FLIP per scene, and\n"
    "                        whether it held: its FLIP against Phong in fp64 <= E\n"
    "                        and its GPU time <= 1.1 x the fastest model within E\n"
    "  --specular MODEL      phong | blinn (default: each material's)\n"
    "  --size WxH            image size (default 1920x1080)\n"
    "  --frames N            timed frames (default 10)\n"
    "  --warmup N            untimed frames first (default 2)\n"
    "  --precision P         fp16 | fp32 | fp64 (default fp32)\n"
    "  --color-format F      rgba32f | rgba16f: the colour attachment (default rgba32f)\n"
    "  --samples N           MSAA samples per pixel, 1 | 4 on lavapipe (default 1)\n"
    "  --lights N            point lights of procedural scenes (default 4)\n"
    "  --time T              glTF files: the pose at T seconds (default 0), as render;\n"
    "                        the host time to pose it is reported per vertex\n"
    "  --animation A         all | none, or an index or a name, as render (default:\n"
    "                        the first)\n"
    "  --sweep NAME=V1,V2..  tessellation=20,...,2000000 | lights=1,...,256 |\n"
    "                        size=WxH,... | samples=1,4,16,... (a rect light's samples)\n"
    "  --no-error            skip the references and the error\n"
    "  --vertex-cache        reorder indices with meshoptimizer's vertex-cache optimiser\n"
    "                        (not those of BLEND materials: their order is their blending order)\n"
    "  --render-area A       bounded | whole: each frame clears and renders the\n"
    "                        screen-space bounds of the scene (default) or the\n"
    "                        whole image (to measure a full clear)\n"
    "  --pipelines LIST      specialised,uber: time the scene-specialised pipelines\n"
    "                        and/or the --uber ones (all terms, runtime switches),\n"
    "                        frames interleaved (default specialised)\n"
    "  --environment, --environment-rotation, --environment-intensity: as for\n"
    "                        render; every run and the fp64 Phong reference are\n"
    "                        lit by it, its prefilter timed once (not in frame times)\n"
    "  --json FILE           the report as JSON (schema: docs/bench.md)\n"
    "  --csv FILE            one row per run\n"
    "  --quiet               no progress line on stderr\n"
    "  -h, --help            this text\n";

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

int bench_command(const std::vector<std::string>& argv) {
  OptionSpec spec{{"--shading", "--specular", "--size", "--frames", "--warmup", "--precision", "--lights", "--sweep",
                   "--json", "--csv", "--pipelines", "--color-format", "--samples", "--render-area", "--error-budget",
                   "--time", "--animation", "--environment", "--environment-rotation", "--environment-intensity"},
                  {"--no-error", "--vertex-cache", "--quiet", "-h", "--help"}};
  Args args(argv, spec);
  if (args.flag("-h") || args.flag("--help")) {
    std::fputs(kBenchHelp, stdout);
    return 0;
  }
  bench::BenchOptions o;
  o.scenes = args.positionals();
  if (o.scenes.empty()) fail(ErrorKind::Usage, "bench needs at least one scene (see vkphong bench --help)");
  if (auto s = args.value("--shading")) {
    o.models.clear();
    for (const auto& name : split(*s, ',')) {
      auto m = parse_shading_model(name);
      if (!m) fail(ErrorKind::Usage, "--shading " + name + ": expected one of " + shading_model_names());
      o.models.push_back(*m);
    }
    if (o.models.empty()) fail(ErrorKind::Usage, "--shading: empty list");
  }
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
  if (auto map = resolve_environment(environment_settings_from(args)))
    o.environment = std::make_shared<const EnvironmentMap>(std::move(*map));
  if (auto a = args.value("--animation")) o.animation = parse_animation_choice(*a);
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
  if (auto s = args.value("--pipelines")) {
    o.uber_modes.clear();
    for (const auto& name : split(*s, ',')) {
      if (name != "specialised" && name != "uber") fail(ErrorKind::Usage, "--pipelines " + name + ": expected specialised or uber");
      o.uber_modes.push_back(name == "uber");
    }
  }
  o.error = !args.flag("--no-error");
  o.vertex_cache = args.flag("--vertex-cache");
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
