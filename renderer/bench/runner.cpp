#include "bench/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "bench/exact_sphere.h"
#include "bench/procedural.h"
#include "bench/skinning_cost.h"
#include "bench/vertex_order.h"
#include "frame/frame_renderer.h"
#include "frame/render_target.h"
#include "requirements/requirements.h"
#include "scene/gltf_loader.h"
#include "shading/auto_shading.h"
#include "util/error.h"
#include "util/parse.h"
#include "vk/context.h"

namespace vkphong::bench {
namespace {

// Lighting arithmetic per evaluation, counted by hand from shaders/lighting.glsl
// for a single-sided Phong material and a point light without a cone (an FMA
// counts as 2): per light L, distance and attenuation ~20, N.L and diffuse ~12,
// R, R.V and pow ~26, terminator fade and accumulation ~12; per evaluation
// normalising N and V, ambient and emission ~24.
constexpr double kFlopsPerLight = 70.0;
constexpr double kFlopsPerEvaluation = 24.0;
// fast-phong's per-fragment work, counted by hand from shaders/fast_phong.frag
// (beauty build): barycentrics clamped and renormalised ~10, the six quadratic
// weights ~18, two six-term vec3 sums ~72, their rescale, clamps, texel tint
// and the final sum ~30. It is all of what runs per fragment, so unlike the
// other models' interpolation it is counted.
constexpr double kFlopsPerQuadraticFragment = 130.0;

struct Variant {
  std::string label;
  Scene scene;
  double pose_ms = 0;  // host time to pose a glTF file (pose_of)
  bool exact_sphere = false;
  bool from_file = false;     // a glTF file (else procedural)
  bool vertex_cache = false;  // its triangles reordered (bench/vertex_order.h)
  int width = 0, height = 0;
  std::string sweep_value;
};

// A file posed as o asks, with the median host time of kPoseSamples poses when
// it animates, skins or morphs anything (else 0).
Variant posed_file(const std::string& path, const BenchOptions& o) {
  LoadOptions load;
  load.animation = o.animation;
  load.time = o.time;
  const GltfSource source(path, load);
  Variant v;
  v.label = path;
  v.from_file = true;
  std::vector<double> ms;
  constexpr int kPoseSamples = 5;
  for (int i = 0; i < kPoseSamples; ++i) {
    const auto start = std::chrono::steady_clock::now();
    v.scene = source.scene_at(o.animation, o.time);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (v.scene.pose.empty()) break;
  }
  if (!v.scene.pose.empty()) v.pose_ms = summarize(ms).median;
  return v;
}

std::vector<Variant> variants_of(const std::string& spec_text, const BenchOptions& o) {
  ProceduralSpec spec;
  spec.lights = o.lights;
  const bool procedural = parse_procedural(spec_text, spec);
  const std::string& sweep = o.sweep.name;
  if (!procedural && (sweep == "tessellation" || sweep == "lights" || sweep == "samples"))
    fail(ErrorKind::Usage, "--sweep " + sweep + " needs procedural scenes (sphere[:T] or torus[:T]), not " + spec_text);
  std::vector<Variant> out;
  auto make = [&](const ProceduralSpec& s, int w, int h, const std::string& value) {
    Variant v;
    if (procedural) {
      v.scene = make_procedural_scene(s);
      v.label = describe(s);
      v.exact_sphere = s.shape == Shape::Sphere;
    } else {
      v = posed_file(spec_text, o);
    }
    v.width = w;
    v.height = h;
    v.sweep_value = value;
    return v;
  };
  if (sweep.empty()) {
    out.push_back(make(spec, o.width, o.height, ""));
    return out;
  }
  for (const std::string& value : o.sweep.values) {
    ProceduralSpec s = spec;
    int w = o.width, h = o.height;
    if (sweep == "size") {
      if (std::sscanf(value.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        fail(ErrorKind::Usage, "--sweep size=" + value + ": expected WxH");
    } else {
      const double x = parse_real(value).value_or(0.0);
      if (!(x >= 1 && x <= 1e8)) fail(ErrorKind::Usage, "--sweep " + sweep + ": bad value \"" + value + "\"");
      if (sweep == "tessellation") s.triangles = size_t(x);
      else if (sweep == "lights") {
        if (x > 256) fail(ErrorKind::Usage, "--sweep lights: at most 256");
        s.lights = int(x);
      } else if (sweep == "samples") s.samples = int(x);
      else fail(ErrorKind::Usage, "--sweep " + sweep + ": expected tessellation, lights, size or samples");
    }
    Variant v = make(s, w, h, value);
    if (sweep == "tessellation") v.sweep_value = std::to_string(v.scene.triangle_count());
    if (sweep == "samples") v.sweep_value = std::to_string(v.scene.lights.size());
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

TimeStats summarize(std::vector<double> v) {
  TimeStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return s;
}

// The model's cost terms (kShadingModels) applied to the frame's counts.
double estimate_flops(ShadingModel model, uint64_t vs, uint64_t fs, size_t lights, uint64_t gs,
                      uint64_t lit_pixels) {
  const double per_evaluation = kFlopsPerEvaluation + kFlopsPerLight * double(lights);
  const ShadingCost& c = shading_model_info(model).cost;
  const double evaluations =
      c.vertex * double(vs) + c.fragment * double(fs) + c.primitive * double(gs) + c.lit_pixel * double(lit_pixels);
  return evaluations * per_evaluation + c.quadratic_fragment * double(fs) * kFlopsPerQuadraticFragment;
}

std::vector<BenchReport::Fit> fit_runs(const std::vector<RunResult>& runs) {
  std::vector<BenchReport::Fit> fits;
  for (ShadingModel m : kAllShadingModels) {
    const std::string model = to_string(m);
    std::vector<CostSample> samples;
    for (const auto& r : runs)
      if (r.shading == model && r.pipeline != "uber")  // the cost model is of the specialised pipelines
        samples.push_back({r.gpu_ms.median, double(r.vs_invocations), double(r.fs_invocations), double(r.lights)});
    for (bool extended : {false, true}) {
      if (samples.size() < (extended ? 5u : 4u)) continue;
      if (auto f = fit_cost_model(samples, extended)) fits.push_back({model, *f});
    }
  }
  return fits;
}

namespace {

RenderSettings base_settings(const Variant& v, const BenchOptions& o) {
  RenderSettings base;
  base.width = v.width;
  base.height = v.height;
  base.specular = o.specular;
  base.precision = o.precision;
  base.color_format = o.color_format;
  base.samples = o.msaa_samples;
  base.bounded_render_area = o.bounded_render_area;
  base.environment = o.environment;
  // The bench draws each frame many times: a pipeline per material pays for
  // itself (RenderSettings::max_baked_materials); the JSON says what each run used.
  base.max_baked_materials = SceneRequirements::kMaxBakedMaterials;
  return base;
}

// The references a variant's images are compared with, once per variant: the
// mesh reference (fp64 Phong into RGBA32F, one sample, whatever is benched),
// and before it the exact sphere where the scene is one (without an
// environment, which it does not model). Sets *camera.
std::vector<std::pair<std::string, Image>> references_of(FrameRenderer& renderer, const Variant& v,
                                                         const RenderSettings& base,
                                                         std::optional<SpecularModel> specular, Camera* camera) {
  std::vector<std::pair<std::string, Image>> references;
  RenderSettings ref = base;
  ref.shading = ShadingModel::Phong;
  ref.precision = Precision::Fp64;
  ref.color_format = ColorFormat::Rgba32f;
  ref.samples = 1;
  auto frame = renderer.prepare(v.scene, ref, camera);
  frame->draw();
  references.emplace_back("phong-fp64-mesh", frame->read_image());
  if (v.exact_sphere && !base.environment)  // the exact sphere knows no environment
    references.insert(references.begin(),
                      {"exact-sphere", exact_sphere_image(v.scene, *camera, v.width, v.height, specular)});
  return references;
}

// What a run is of, before it runs.
// A prepare() note (a fallback, a clamped value) once per variant and model: the pipeline kinds repeat it.
void add_note_once(std::vector<std::string>& notes, const std::string& note) {
  if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
}

RunResult new_run(const Variant& v, ShadingModel model, bool uber, const BenchOptions& o) {
  RunResult r;
  r.scene = v.label;
  r.shading = to_string(model);
  r.pipeline = uber ? "uber" : "specialised";
  r.specular = o.specular ? to_string(*o.specular) : "per material";
  r.precision = to_string(o.precision);
  r.color_format = to_string(o.color_format);
  r.msaa_samples = o.msaa_samples;
  r.sweep_name = o.sweep.name;
  r.sweep_value = v.sweep_value;
  r.width = v.width;
  r.height = v.height;
  r.vertices = v.scene.vertex_count();
  r.triangles = v.scene.triangle_count();
  r.pose = v.scene.pose;
  r.pose_ms = v.pose_ms;
  r.lights = v.scene.lights.size();
  r.frames = o.frames;
  r.vertex_cache = v.vertex_cache;
  return r;
}

// After its frames: times, the last frame's counts, its image's errors, what it wrote, its flops.
void finish_run(RunResult& r, ShadingModel model, const PreparedFrame& frame, const FrameStats& last,
                const std::vector<std::pair<std::string, Image>>& references) {
  r.gpu_ms = summarize(r.gpu_ms_frames);
  r.cpu_ms = summarize(r.cpu_ms_frames);
  static_cast<FrameCounts&>(r) = last;
  const Image image = frame.read_image();
  r.covered_pixels = covered_pixels(image);
  for (const auto& [name, ref] : references) r.errors.push_back(compare_images(image, ref, name));
  const VkRect2D area = frame.render_area();
  r.render_area[0] = area.offset.x;
  r.render_area[1] = area.offset.y;
  r.render_area[2] = int(area.extent.width);
  r.render_area[3] = int(area.extent.height);
  r.bytes_written = frame.attachment_bytes();  // colour (+ MSAA) + D32 depth, once each
  const uint64_t lit = r.covered_pixels > r.reduced_interpolated ? r.covered_pixels - r.reduced_interpolated : 0;
  r.flops_estimate = estimate_flops(model, r.vs_invocations, r.fs_invocations, r.lights, r.gs_primitives, lit);
}

}  // namespace

namespace {

// One prepared frame per pipeline kind (specialised, --uber) of `scene` with
// `settings`, their frames interleaved so both see the same machine noise.
void time_frames(FrameRenderer& renderer, const Variant& v, const Scene& scene, const RenderSettings& settings,
                 ShadingModel model, const std::string& label, Camera& camera,
                 const std::vector<std::pair<std::string, Image>>& references, const BenchOptions& o,
                 BenchReport& report) {
  std::vector<std::unique_ptr<PreparedFrame>> frames;
  std::vector<RunResult> results;
  for (bool uber : o.uber_modes) {
    RenderSettings s = settings;
    s.uber = uber;
    std::vector<std::string> notes;
    frames.push_back(renderer.prepare(scene, s, &camera, &notes));
    if (s.environment && report.environment_prefilter_ms < 0.0) {
      report.environment_prefilter_ms = frames.back()->environment_prefilter_ms();
      char note[200];
      std::snprintf(note, sizeof note,
                    "environment %dx%d prefiltered on the device in %.1f ms (timestamps), once per prepared frame: "
                    "in no frame time",
                    s.environment->width, s.environment->height, report.environment_prefilter_ms);
      report.notes.push_back(note);
    }
    for (const std::string& n : notes) add_note_once(report.notes, v.label + " " + label + ": " + n);
    results.push_back(new_run(v, model, uber, o));
    results.back().shading = label;
    results.back().per_draw_values = frames.back()->per_draw_values(model);
  }
  for (int i = 0; i < o.warmup; ++i)
    for (auto& frame : frames) frame->draw();
  std::vector<FrameStats> last(frames.size());
  for (int i = 0; i < o.frames; ++i)
    for (size_t k = 0; k < frames.size(); ++k) {
      last[k] = frames[k]->draw();
      results[k].gpu_ms_frames.push_back(last[k].gpu_ms);
      results[k].cpu_ms_frames.push_back(last[k].cpu_ms);
    }
  for (size_t k = 0; k < frames.size(); ++k) {
    finish_run(results[k], model, *frames[k], last[k], references);
    report.runs.push_back(std::move(results[k]));
  }
}

void time_model(FrameRenderer& renderer, const Variant& v, const RenderSettings& base, ShadingModel model,
                Camera& camera, const std::vector<std::pair<std::string, Image>>& references, const BenchOptions& o,
                BenchReport& report) {
  RenderSettings settings = base;
  settings.shading = model;
  time_frames(renderer, v, v.scene, settings, model, to_string(model), camera, references, o, report);
}

// The mean FLIP against Phong in fp64 on the same mesh (the budget's reference).
double flip_vs_phong(const RunResult& r) {
  for (const ErrorStats& e : r.errors)
    if (e.reference == "phong-fp64-mesh") return e.flip_mean;
  return r.errors.empty() ? 1.0 : r.errors[0].flip_mean;
}

// --shading auto at the budget, timed as the models were, and its verdict:
// FLIP <= E and GPU time <= 1.1 x that of the fastest single model within E
// (the variant's runs just before it). GPU time here is the fastest of the
// timed frames: on a shared machine other processes only ever add time, and
// medians of identical frames (auto = Phong) were measured 1.3x apart.
void time_auto(FrameRenderer& renderer, const Variant& v, const RenderSettings& base, Camera& camera,
               const std::vector<std::pair<std::string, Image>>& references, const BenchOptions& o,
               BenchReport& report) {
  const size_t first = report.runs.size() - o.models.size() * o.uber_modes.size();
  Scene scene = v.scene;
  const AutoShading d = decide_auto_shading(scene, camera, v.width, v.height, *o.error_budget);
  apply_auto_shading(scene, d);
  RenderSettings settings = base;
  settings.shading = uniform_model(d);
  time_frames(renderer, v, scene, settings, settings.shading.value_or(ShadingModel::Phong), "auto", camera, references, o,
              report);
  RunResult& a = report.runs.back();
  const double budget = *o.error_budget;
  const RunResult* fastest = nullptr;
  for (size_t i = first; i + 1 < report.runs.size(); ++i)
    if (flip_vs_phong(report.runs[i]) <= budget && (!fastest || report.runs[i].gpu_ms.min < fastest->gpu_ms.min))
      fastest = &report.runs[i];
  const double f = flip_vs_phong(a);
  char why[256];
  std::snprintf(why, sizeof why, "FLIP %.3g %s %.3g; fastest frame %.3f ms vs %s", f, f <= budget ? "<=" : ">", budget,
                a.gpu_ms.min, fastest ? "" : "no single model within the budget");
  std::string verdict = why;
  bool holds = f <= budget;
  if (fastest) {
    std::snprintf(why, sizeof why, "%s's %.3f ms (x%.2f)", fastest->shading.c_str(), fastest->gpu_ms.min,
                  a.gpu_ms.min / std::max(fastest->gpu_ms.min, 1e-9));
    verdict += why;
    holds = holds && a.gpu_ms.min <= 1.1 * fastest->gpu_ms.min;
  }
  std::string picks;
  for (const DrawChoice& c : d.draws)
    if (picks.find(to_string(c.model)) == std::string::npos) picks += (picks.empty() ? "" : ",") + std::string(to_string(c.model));
  a.auto_verdict = (holds ? "holds: " : "fails: ") + verdict + " (picked " + picks + ", decided in " +
                   std::to_string(d.decide_ms) + " ms)";
}

}  // namespace

BenchReport run_bench(const vk::Context& ctx, const BenchOptions& o) {
  if (o.scenes.empty()) fail(ErrorKind::Usage, "bench needs at least one scene (a .gltf/.glb, sphere[:T] or torus[:T])");
  BenchReport report;
  report.device = ctx.device_name();
  report.driver = ctx.driver_info();
  report.version = VKPHONG_VERSION;
  if (const char* threads = std::getenv("LP_NUM_THREADS")) report.lp_num_threads = threads;
  FrameRenderer renderer(ctx);
  const bool tty = isatty(2);
  // Count the runs for the progress line.
  size_t total = 0, done = 0;
  std::vector<std::vector<Variant>> all;
  for (const auto& s : o.scenes) {
    all.push_back(variants_of(s, o));
    for (const Variant& v : all.back())
      report.source_files.insert(report.source_files.end(), v.scene.source_files.begin(), v.scene.source_files.end());
    total += all.back().size() * o.models.size();  // progress counts models; pipeline kinds share a step
  }
  for (auto& variants : all)
    for (Variant& v : variants) {
      // Files in the vertex-cache order by default, procedural scenes as generated.
      if (o.vertex_cache.value_or(v.from_file) && vertex_cache_order_available()) {
        reorder_for_vertex_cache(v.scene);
        v.vertex_cache = true;
      }
      const RenderSettings base = base_settings(v, o);
      // A file without lights is drawn with the default rig, as render draws it
      // (procedural scenes always carry their own lights and ambient).
      std::vector<std::string> lighting;
      resolve_lighting(v.scene, base, &lighting);
      for (const std::string& n : lighting) report.notes.push_back(v.label + ": " + n);
      if (!v.scene.pose.empty()) {
        char cost[160];
        std::snprintf(cost, sizeof cost, "host %.3f ms for %zu vertices, %.1f ns per vertex", v.pose_ms,
                      v.scene.vertex_count(), v.scene.vertex_count() ? v.pose_ms * 1e6 / double(v.scene.vertex_count()) : 0.0);
        report.notes.push_back(v.label + ": posed as " + v.scene.pose + " (sampling, morphing, skinning and rebuilding the scene: " +
                               cost + ")");
      }
      Camera camera;
      const std::vector<std::pair<std::string, Image>> references =
          o.error ? references_of(renderer, v, base, o.specular, &camera) : std::vector<std::pair<std::string, Image>>{};
      for (ShadingModel model : o.models) {
        ++done;
        if (o.progress)
          std::fprintf(stderr, "%sbench: [%zu/%zu] %s %s %dx%d%s%s%s", tty ? "\r\033[K" : "", done, total, v.label.c_str(),
                       to_string(model), v.width, v.height, o.sweep.name.empty() ? "" : " ",
                       o.sweep.name.empty() ? "" : (o.sweep.name + "=" + v.sweep_value).c_str(), tty ? "" : "\n");
        time_model(renderer, v, base, model, camera, references, o, report);
      }
      if (o.error_budget) time_auto(renderer, v, base, camera, references, o, report);
      RenderSettings skinning = base;
      skinning.shading = o.models.front();
      // Small, so that the vertex stage, not the fragments, is most of the frame.
      skinning.height = std::max(1, kSkinningBenchWidth * v.height / std::max(v.width, 1));
      skinning.width = kSkinningBenchWidth;
      if (auto cost = measure_skinning_cost(renderer, v.scene, skinning, v.label, o.frames, o.warmup)) {
        report.notes.push_back(describe(*cost));
        report.skinning.push_back(*cost);
      }
    }
  if (o.progress && tty) std::fputs("\n", stderr);
  report.fits = fit_runs(report.runs);
  return report;
}

}  // namespace vkphong::bench
