#include "bench/run_timing.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "bench/error_metrics.h"
#include "bench/flops.h"
#include "bench/time_stats.h"
#include "frame/prepared_frame.h"

namespace vkphong::bench {
namespace {

// A prepare() note (a fallback, a clamped value) once per variant and model: the pipeline kinds repeat it.
void add_note_once(std::vector<std::string>& notes, const std::string& note) {
  if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
}

// What a run is of, before it runs.
RunResult new_run(const SceneVariant& v, ShadingModel model, bool uber, const BenchOptions& o) {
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
                const ReferenceImages& references) {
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

void time_interleaved(FrameRenderer& renderer, const SceneVariant& v, const std::vector<TimedRun>& runs,
                      Camera& camera, const ReferenceImages& references, const BenchOptions& o, BenchReport& report) {
  std::vector<std::unique_ptr<PreparedFrame>> frames;
  std::vector<RunResult> results;
  std::vector<ShadingModel> models;
  for (const TimedRun& run : runs)
    for (bool uber : o.uber_modes) {
      RenderSettings s = run.settings;
      s.uber = uber;
      std::vector<std::string> notes;
      frames.push_back(renderer.prepare(*run.scene, s, &camera, &notes));
      if (s.environment && report.environment_prefilter_ms < 0.0) {
        report.environment_prefilter_ms = frames.back()->environment_prefilter_ms();
        char note[200];
        std::snprintf(note, sizeof note,
                      "environment %dx%d prefiltered on the device in %.1f ms (timestamps), once per prepared frame: "
                      "in no frame time",
                      s.environment->width, s.environment->height, report.environment_prefilter_ms);
        report.notes.push_back(note);
      }
      for (const std::string& n : notes) add_note_once(report.notes, v.label + " " + run.label + ": " + n);
      results.push_back(new_run(v, run.model, uber, o));
      results.back().shading = run.label;
      results.back().per_draw_values = frames.back()->per_draw_values(run.model);
      models.push_back(run.model);
    }
  const size_t n = frames.size();
  // Each round in its own order (a fixed seed: the same orders every bench):
  // a frame's time depends on the frame drawn before it (a heavy frame's
  // caches and threads), so no run may always follow the same one.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t(0));
  std::mt19937 shuffler(1);
  for (int i = 0; i < o.warmup; ++i)
    for (size_t k : order) frames[k]->draw();
  std::vector<FrameStats> last(n);
  for (int i = 0; i < o.frames; ++i) {
    std::shuffle(order.begin(), order.end(), shuffler);
    for (size_t k : order) {
      last[k] = frames[k]->draw();
      results[k].gpu_ms_frames.push_back(last[k].gpu_ms);
      results[k].cpu_ms_frames.push_back(last[k].cpu_ms);
    }
  }
  for (size_t k = 0; k < n; ++k) {
    finish_run(results[k], models[k], *frames[k], last[k], references);
    report.runs.push_back(std::move(results[k]));
  }
}

void time_frames(FrameRenderer& renderer, const SceneVariant& v, const Scene& scene, const RenderSettings& settings,
                 ShadingModel model, const std::string& label, Camera& camera, const ReferenceImages& references,
                 const BenchOptions& o, BenchReport& report) {
  time_interleaved(renderer, v, {TimedRun{&scene, settings, model, label}}, camera, references, o, report);
}

void time_model(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base, ShadingModel model,
                Camera& camera, const ReferenceImages& references, const BenchOptions& o, BenchReport& report) {
  RenderSettings settings = base;
  settings.shading = model;
  time_frames(renderer, v, v.scene, settings, model, to_string(model), camera, references, o, report);
}

}  // namespace vkphong::bench
