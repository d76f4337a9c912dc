// The bench's run order: every scene's variants, every model (with --shading
// auto, all interleaved), then the skinning measure; run_timing.cpp times them.
#include "bench/runner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "bench/auto_run.h"
#include "bench/progress.h"
#include "bench/references.h"
#include "bench/run_fits.h"
#include "bench/run_timing.h"
#include "bench/scene_variants.h"
#include "bench/skinning_cost.h"
#include "bench/vertex_order.h"
#include "frame/frame_renderer.h"
#include "requirements/requirements.h"
#include "util/error.h"
#include "vk/context.h"

namespace vkphong::bench {
namespace {

RenderSettings base_settings(const SceneVariant& v, const BenchOptions& o) {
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

// A file without lights is drawn with the default rig, as render draws it
// (procedural scenes always carry their own lights and ambient); a posed file
// says what posing it cost.
void resolve_variant_lighting(SceneVariant& v, const RenderSettings& base, BenchReport& report) {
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
}

// Skinning's per-vertex cost where the variant skins anything (skinning_cost.h).
void measure_variant_skinning(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base,
                              const BenchOptions& o, BenchReport& report) {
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

// Every run of one variant: its references, each model, auto, skinning.
void bench_variant(FrameRenderer& renderer, SceneVariant& v, const BenchOptions& o, BenchProgress& progress,
                   BenchReport& report) {
  // Files in the vertex-cache order by default, procedural scenes as generated.
  if (o.vertex_cache.value_or(v.from_file) && vertex_cache_order_available()) {
    reorder_for_vertex_cache(v.scene);
    v.vertex_cache = true;
  }
  const RenderSettings base = base_settings(v, o);
  resolve_variant_lighting(v, base, report);
  Camera camera;
  const ReferenceImages references =
      o.error ? references_of(renderer, v, base, o.specular, &camera) : ReferenceImages{};
  if (o.error_budget) {  // the models and auto interleaved, for auto's verdict (auto_run.h)
    const AutoRun automatic = prepare_auto(v, base, camera, o);
    std::vector<TimedRun> runs;
    for (ShadingModel model : o.models) {
      progress.step(v.label, model, v.width, v.height, o.sweep.name.empty() ? "" : o.sweep.name + "=" + v.sweep_value);
      RenderSettings settings = base;
      settings.shading = model;
      runs.push_back(TimedRun{&v.scene, settings, model, to_string(model)});
    }
    runs.push_back(automatic.timed());
    const size_t first = report.runs.size();
    time_interleaved(renderer, v, runs, camera, references, o, report);
    judge_auto(automatic, first, o, report);
  } else {
    for (ShadingModel model : o.models) {
      progress.step(v.label, model, v.width, v.height, o.sweep.name.empty() ? "" : o.sweep.name + "=" + v.sweep_value);
      time_model(renderer, v, base, model, camera, references, o, report);
    }
  }
  measure_variant_skinning(renderer, v, base, o, report);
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
  // Every variant first (a bad sweep value fails before anything is drawn), counting the runs for the progress line.
  size_t total = 0;
  std::vector<std::vector<SceneVariant>> all;
  for (const auto& s : o.scenes) {
    all.push_back(variants_of(s, o));
    for (const SceneVariant& v : all.back())
      report.source_files.insert(report.source_files.end(), v.scene.source_files.begin(), v.scene.source_files.end());
    total += all.back().size() * o.models.size();  // progress counts models; pipeline kinds share a step
  }
  BenchProgress progress(o.progress, total);
  for (auto& variants : all)
    for (SceneVariant& v : variants) bench_variant(renderer, v, o, progress, report);
  progress.finish();
  report.fits = fit_runs(report.runs);
  return report;
}

}  // namespace vkphong::bench
