// The bench: for each scene (a glTF file or a procedural "sphere:T"/"torus:T"),
// sweep point and shading model, one PreparedFrame is prepared once and drawn
// `warmup` + `frames` times; the frames after the warm-up give the GPU time
// (timestamps around the draws) and the CPU time (submit to fence), reported
// as median, min and max, and the exact pipeline-statistics counts. The last
// frame's image is compared with the references (error_metrics.h).
#pragma once

#include <functional>
#include <iterator>
#include <optional>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/cost_model.h"
#include "bench/error_metrics.h"
#include "bench/time_stats.h"
#include "frame/frame_counts.h"
#include "scene/pose.h"
#include "scene/scene.h"
#include "shading/render_settings.h"

namespace vkphong { namespace vk { class Context; } }

namespace vkphong::bench {

struct Sweep {
  std::string name;                 // "", "tessellation", "lights", "size", "samples"
  std::vector<std::string> values;  // as given, e.g. "20000" or "640x480"
};

struct BenchOptions {
  std::vector<std::string> scenes;  // paths or procedural specs
  std::vector<ShadingModel> models{std::begin(kAllShadingModels), std::end(kAllShadingModels)};
  std::optional<SpecularModel> specular;
  int width = 1920, height = 1080;
  int frames = 10, warmup = 2;
  Precision precision = Precision::Fp32;
  ColorFormat color_format = ColorFormat::Rgba32f;  // of the colour attachment
  int msaa_samples = 1;             // --samples: MSAA samples per pixel (not a light's samples)
  Sweep sweep;
  int lights = 4;                   // procedural scenes, when not swept
  bool error = true;                // compute the references and the error
  // The triangle order (bench/vertex_order.h): true reorders every scene, false
  // none; unset, glTF files (what an offline optimiser would store) and not
  // procedural scenes (generated in a cache-friendly order already).
  std::optional<bool> vertex_cache;
  bool progress = true;             // a progress line on stderr
  // Which pipelines to time: specialised to the scene (false) and/or --uber
  // (true); with both, their frames are interleaved.
  std::vector<bool> uber_modes{false};
  // Each frame clears and renders the bounds of what is drawn (false: --render-area whole).
  bool bounded_render_area = true;
  // --error-budget E: also a run of --shading auto per scene, and its verdict
  // against the single models (RunResult::auto_verdict).
  std::optional<double> error_budget;
  // glTF files: the pose drawn (render's --animation and --time).
  AnimationChoice animation;
  double time = 0.0;
  // --environment: every run (and the fp64 Phong reference) lit by it too.
  std::shared_ptr<const EnvironmentMap> environment;
};

struct RunResult : FrameCounts {  // the counts of the run's last frame
  std::string scene, shading, pipeline, specular, precision;  // pipeline: "specialised" or "uber"
  std::string sweep_name, sweep_value;
  std::string color_format = "rgba32f";
  int msaa_samples = 1;
  int width = 0, height = 0;
  size_t vertices = 0, triangles = 0, lights = 0, covered_pixels = 0;
  int frames = 0;
  TimeStats gpu_ms, cpu_ms;
  std::vector<double> gpu_ms_frames, cpu_ms_frames;
  bool vertex_cache = false;
  std::vector<ErrorStats> errors;   // [0] is the primary ("error" in the JSON)
  // shading "auto" only: "holds" or "fails: ...", from its FLIP against Phong
  // fp64 and its time against the fastest single model meeting the budget.
  std::string auto_verdict;
  // shading "auto" where every draw got one model that also has a run: that
  // model (auto's frame is its pipeline), else "".
  std::string auto_same_pipeline_as;
  double bytes_written = 0;         // colour + depth attachments, once each
  double flops_estimate = 0;        // lighting arithmetic, see docs/bench.md
  // A glTF file with animations, skins or morph targets: what was drawn and the
  // host time to pose it (sample, morph, skin and rebuild the scene), median of
  // kPoseSamples; pose.empty(): a static scene, not measured.
  std::string pose;
  double pose_ms = 0;
  int render_area[4] = {0, 0, 0, 0};  // x, y, width, height: what each frame cleared and rendered
  std::string per_draw_values;        // SceneRequirements::per_draw_values of the run's model
};

// A skinned file's per-vertex GPU cost of skinning (bench/skinning_cost.h):
// the same mesh in the same pose drawn skinned on the GPU and with the host's
// skinned vertices (no skinning in the pipeline), frames interleaved.
struct SkinningCost {
  std::string scene, shading;
  int width = 0, height = 0;     // drawn at (kSkinningBenchWidth wide)
  size_t skinned_vertices = 0;   // of the scene's vertices, those a skin moves
  uint64_t vs_invocations = 0;   // per frame, the skinned frame's (the same mesh: the other's are equal)
  TimeStats skinned_ms, unskinned_ms;  // GPU time per frame (timestamps)
  double ns_per_vertex = 0;      // (skinned - unskinned median) / vs_invocations
};

struct BenchReport {
  std::string device, driver, version;
  std::string lp_num_threads;       // the LP_NUM_THREADS environment variable, "" when unset
  std::vector<RunResult> runs;
  struct Fit {
    std::string shading;
    CostFit fit;
  };
  std::vector<Fit> fits;            // per shading model, both forms, when enough runs
  std::vector<std::filesystem::path> source_files;  // every file the scenes were read from (outputs must not be one)
  std::vector<std::string> notes;   // e.g. a file drawn with the default lights; the CLI prints them
  std::vector<SkinningCost> skinning;  // per skinned variant
  // With an environment: the device prefilter's GPU time (timestamps) of the
  // first prepared frame; once per prepared frame, not in any frame's time. < 0: none.
  double environment_prefilter_ms = -1.0;
};

// Throws vkphong::Error (Usage for bad sweeps or scenes).
BenchReport run_bench(const vk::Context& ctx, const BenchOptions& options);

}  // namespace vkphong::bench
