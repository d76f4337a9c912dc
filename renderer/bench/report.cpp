#include "bench/report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "util/utf8.h"

namespace vkphong::bench {
namespace {

nlohmann::json stats_json(const TimeStats& s) { return {{"median", s.median}, {"min", s.min}, {"max", s.max}}; }

nlohmann::json error_json(const ErrorStats& e) {
  return {{"reference", e.reference}, {"rmse", e.rmse}, {"max_rel", e.max_rel}, {"p99_rel", e.p99_rel},
          {"flip_mean", e.flip_mean},           {"compared_pixels", e.compared_pixels}, {"coverage_mismatch", e.coverage_mismatch}};
}

}  // namespace

std::string to_json(const BenchReport& report) {
  nlohmann::json j;
  j["device"] = report.device;
  j["driver"] = report.driver;
  j["vkphong_version"] = report.version;
  j["lp_num_threads"] = report.lp_num_threads.empty() ? nlohmann::json(nullptr) : nlohmann::json(report.lp_num_threads);
  j["environment_prefilter_ms"] =
      report.environment_prefilter_ms < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(report.environment_prefilter_ms);
  j["runs"] = nlohmann::json::array();
  for (const auto& r : report.runs) {
    nlohmann::json run = {
        {"scene", r.scene}, {"shading", r.shading}, {"pipeline", r.pipeline}, {"specular", r.specular}, {"precision", r.precision},
        {"width", r.width}, {"height", r.height}, {"vertices", r.vertices}, {"triangles", r.triangles},
        {"lights", r.lights}, {"covered_pixels", r.covered_pixels}, {"frames", r.frames},
        {"gpu_ms", stats_json(r.gpu_ms)}, {"cpu_ms", stats_json(r.cpu_ms)},
        {"gpu_ms_frames", r.gpu_ms_frames}, {"cpu_ms_frames", r.cpu_ms_frames},
        {"vs_invocations", r.vs_invocations}, {"gs_invocations", r.gs_invocations},
        {"gs_primitives", r.gs_primitives}, {"fs_invocations", r.fs_invocations},
        {"cs_invocations", r.cs_invocations}, {"reduced_interpolated", r.reduced_interpolated},
        {"reduced_fallback", r.reduced_fallback},
        {"primitives", r.input_primitives}, {"input_vertices", r.input_vertices},
        {"clipping_invocations", r.clipping_invocations}, {"clipping_primitives", r.clipping_primitives},
        {"statistics", r.has_statistics}, {"vertex_cache_optimised", r.vertex_cache},
        {"bytes_written", r.bytes_written}, {"flops_estimate", r.flops_estimate},
        {"color_format", r.color_format}, {"msaa_samples", r.msaa_samples},
        {"per_draw_values", r.per_draw_values}};
    if (!r.auto_verdict.empty()) run["auto_verdict"] = r.auto_verdict;
    if (!r.auto_same_pipeline_as.empty()) run["auto_same_pipeline_as"] = r.auto_same_pipeline_as;
    // Static scenes: null. Else the pose and its host cost per vertex drawn.
    run["pose"] = r.pose.empty() ? nlohmann::json(nullptr)
                                 : nlohmann::json({{"pose", r.pose}, {"host_ms", r.pose_ms},
                                                   {"host_ns_per_vertex", r.vertices ? r.pose_ms * 1e6 / double(r.vertices) : 0.0}});
    // What each frame cleared and rendered (frame/render_area.h).
    run["render_area"] = {{"x", r.render_area[0]}, {"y", r.render_area[1]}, {"width", r.render_area[2]},
                          {"height", r.render_area[3]}};
    run["sweep"] = r.sweep_name.empty() ? nlohmann::json(nullptr)
                                        : nlohmann::json{{"name", r.sweep_name}, {"value", r.sweep_value}};
    run["error"] = r.errors.empty() ? nlohmann::json(nullptr) : error_json(r.errors.front());
    run["errors"] = nlohmann::json::array();
    for (const auto& e : r.errors) run["errors"].push_back(error_json(e));
    j["runs"].push_back(run);
  }
  // Per skinned scene: skinning's GPU cost per vertex (bench/skinning_cost.h).
  j["skinning"] = nlohmann::json::array();
  for (const auto& c : report.skinning)
    j["skinning"].push_back({{"scene", c.scene}, {"shading", c.shading}, {"width", c.width}, {"height", c.height},
                             {"skinned_vertices", c.skinned_vertices},
                             {"vs_invocations", c.vs_invocations}, {"skinned_gpu_ms", stats_json(c.skinned_ms)},
                             {"unskinned_gpu_ms", stats_json(c.unskinned_ms)}, {"ns_per_vertex", c.ns_per_vertex}});
  j["fits"] = nlohmann::json::array();
  for (const auto& f : report.fits)
    j["fits"].push_back({{"shading", f.shading},
                         {"form", f.fit.per_light_vertex_term ? "t0 + a*V + c*V*L + b*F*L" : "t0 + a*V + b*F*L"},
                         {"t0_ms", f.fit.t0}, {"a_ms_per_vertex", f.fit.a}, {"c_ms_per_vertex_light", f.fit.c},
                         {"b_ms_per_fragment_light", f.fit.b}, {"rms_residual_ms", f.fit.rms_residual},
                         {"max_abs_residual_ms", f.fit.max_abs_residual}, {"r2", f.fit.r2},
                         {"residuals_ms", f.fit.residuals}, {"samples", f.fit.samples}});
  return utf8_json(j).dump(2) + "\n";  // a scene path that is not UTF-8: \xHH, not an exception after the run
}

std::string to_csv(const BenchReport& report) {
  std::ostringstream o;
  o << "scene,shading,specular,precision,sweep,sweep_value,width,height,vertices,triangles,lights,covered_pixels,"
       "frames,gpu_ms_median,gpu_ms_min,gpu_ms_max,cpu_ms_median,cpu_ms_min,cpu_ms_max,input_vertices,primitives,"
       "vs_invocations,clipping_invocations,clipping_primitives,fs_invocations,error_reference,rmse,max_rel,p99_rel,"
       "color_format,msaa_samples,per_draw_values,flip_mean\n";
  for (const auto& r : report.runs) {
    o << '"' << r.scene << "\"," << r.shading << ',' << r.specular << ',' << r.precision << ',' << r.sweep_name << ','
      << r.sweep_value << ',' << r.width << ',' << r.height << ',' << r.vertices << ',' << r.triangles << ','
      << r.lights << ',' << r.covered_pixels << ',' << r.frames << ',' << r.gpu_ms.median << ',' << r.gpu_ms.min << ','
      << r.gpu_ms.max << ',' << r.cpu_ms.median << ',' << r.cpu_ms.min << ',' << r.cpu_ms.max << ','
      << r.input_vertices << ',' << r.input_primitives << ',' << r.vs_invocations << ',' << r.clipping_invocations
      << ',' << r.clipping_primitives << ',' << r.fs_invocations << ',';
    if (r.errors.empty())
      o << ",,,";
    else
      o << r.errors[0].reference << ',' << r.errors[0].rmse << ',' << r.errors[0].max_rel << ','
        << r.errors[0].p99_rel;
    o << ',' << r.color_format << ',' << r.msaa_samples << ',' << r.per_draw_values << ',';
    if (!r.errors.empty()) o << r.errors[0].flip_mean;
    o << '\n';
  }
  return o.str();
}

namespace {

// One row per run, the text columns as wide as their longest entry.
void write_runs_table(std::ostringstream& o, const BenchReport& report) {
  // A file path, "reduced-normals/uber", "phong-fp64-mesh".
  auto shading = [](const RunResult& r) { return r.shading + (r.pipeline == "uber" ? "/uber" : ""); };
  auto reference = [](const RunResult& r) { return r.errors.empty() ? std::string("-") : r.errors[0].reference; };
  size_t scene_w = 5, shading_w = 7, reference_w = 9;  // the headers'
  for (const auto& r : report.runs) {
    scene_w = std::max(scene_w, r.scene.size());
    shading_w = std::max(shading_w, shading(r).size());
    reference_w = std::max(reference_w, reference(r).size());
  }
  auto pad = [](std::string text, size_t width) {
    if (text.size() < width) text.resize(width, ' ');
    return text;
  };
  char line[512];
  std::snprintf(line, sizeof line, " %9s %9s %6s %9s  %-22s %-22s %10s %10s  ", "size", "tris", "lights", "covered",
                "gpu ms med [min-max]", "cpu ms med [min-max]", "vs inv", "fs inv");
  o << pad("scene", scene_w) << " " << pad("shading", shading_w) << line << pad("reference", reference_w);
  std::snprintf(line, sizeof line, " %9s %9s %9s\n", "rmse", "p99 rel", "flip mean");
  o << line;
  for (const auto& r : report.runs) {
    char gpu[64], cpu[64], size[32], rmse[32] = "-", p99[32] = "-", flip[32] = "-";  // "-": no error computed (--no-error)
    if (!r.errors.empty()) {
      std::snprintf(rmse, sizeof rmse, "%.3g", r.errors[0].rmse);
      std::snprintf(p99, sizeof p99, "%.3g", r.errors[0].p99_rel);
      std::snprintf(flip, sizeof flip, "%.3g", r.errors[0].flip_mean);
    }
    std::snprintf(gpu, sizeof gpu, "%.3f [%.3f-%.3f]", r.gpu_ms.median, r.gpu_ms.min, r.gpu_ms.max);
    std::snprintf(cpu, sizeof cpu, "%.3f [%.3f-%.3f]", r.cpu_ms.median, r.cpu_ms.min, r.cpu_ms.max);
    std::snprintf(size, sizeof size, "%dx%d", r.width, r.height);
    std::snprintf(line, sizeof line, " %9s %9zu %6zu %9zu  %-22s %-22s %10llu %10llu  ", size, r.triangles, r.lights,
                  r.covered_pixels, gpu, cpu, (unsigned long long)r.vs_invocations,
                  (unsigned long long)r.fs_invocations);
    o << pad(r.scene, scene_w) << " " << pad(shading(r), shading_w) << line << pad(reference(r), reference_w);
    std::snprintf(line, sizeof line, " %9s %9s %9s\n", rmse, p99, flip);
    o << line;
  }
}

// The auto verdicts and the cost-model fits.
void write_verdicts_and_fits(std::ostringstream& o, const BenchReport& report) {
  char line[512];
  for (const auto& r : report.runs)
    if (!r.auto_verdict.empty()) o << "auto " << r.scene << " " << r.width << "x" << r.height << ": " << r.auto_verdict << "\n";
  for (const auto& f : report.fits) {
    std::snprintf(line, sizeof line,
                  "fit %-8s %s: t0 %.4g ms, a %.4g ns/vertex, c %.4g ns/(vertex*light), b %.4g ns/(fragment*light); "
                  "rms residual %.3g ms, max %.3g ms, R^2 %.4f (%zu runs)\n",
                  f.shading.c_str(), f.fit.per_light_vertex_term ? "[t0+aV+cVL+bFL]" : "[t0+aV+bFL]", f.fit.t0,
                  f.fit.a * 1e6, f.fit.c * 1e6, f.fit.b * 1e6, f.fit.rms_residual, f.fit.max_abs_residual, f.fit.r2,
                  f.fit.samples);
    o << line;
  }
}

// Crossover: Gouraud against Phong at the median run's fragments and lights, extended form.
void write_crossover(std::ostringstream& o, const BenchReport& report) {
  char line[512];
  const CostFit *g = nullptr, *p = nullptr;
  for (const auto& f : report.fits)
    if (f.fit.per_light_vertex_term) {
      if (f.shading == "gouraud") g = &f.fit;
      if (f.shading == "phong") p = &f.fit;
    }
  if (g && p && !report.runs.empty()) {
    const RunResult& r = report.runs[report.runs.size() / 2];
    auto v = crossover_vertices(*g, *p, double(r.fs_invocations), double(r.lights));
    if (v)
      std::snprintf(line, sizeof line,
                    "crossover: at %llu fragments and %zu lights, Gouraud stops being cheaper than Phong at %.4g "
                    "vertex-shader invocations\n",
                    (unsigned long long)r.fs_invocations, r.lights, *v);
    else
      std::snprintf(line, sizeof line, "crossover: none at %llu fragments and %zu lights (the fits do not cross)\n",
                    (unsigned long long)r.fs_invocations, r.lights);
    o << line;
  }
}

}  // namespace

std::string to_table(const BenchReport& report) {
  std::ostringstream o;
  o << "device: " << report.device << " (" << report.driver << ")\n";
  write_runs_table(o, report);
  write_verdicts_and_fits(o, report);
  write_crossover(o, report);
  return o.str();
}

}  // namespace vkphong::bench
