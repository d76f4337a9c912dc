#include "shading/auto_shading.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "scene/camera.h"

namespace vkphong {
namespace {

// The cost model of docs/bench.md (1080p fits, t0 + a V + b F L): a in ns per
// vertex, b in ns per fragment and light, and the fixed ms a model adds to the
// frame, paid once when any draw uses it. Flat, Gouraud and Phong draw the same
// frame (the same attachments and passes, no geometry stage): none adds a fixed
// cost (their fitted t0, 4.3, 3.9 and 1.7 ms, differ by less than the fit's
// residuals, 1.6 ms rms, and at 320x240 flat's and Gouraud's frames of a few
// triangles are faster than Phong's, not slower). Hybrid and fast-phong add a
// geometry stage, reduced-normals a G-buffer and two compute passes: their t0
// minus Phong's. The geometry stage's fixed cost hardly shrinks with the render
// area (fast-phong on one triangle: ~2.8 ms at 64x60, ~4.5 at 246x230, by the
// fastest frames), so the 1080p value is kept at every size (an over-estimate
// on small frames, which keeps the cheaper forward frame).
struct CostRow {
  ShadingModel model;
  double a_ns, b_ns, fixed_ms;
};
// Flat's and Gouraud's a: Phong's 22 times their ratio to Phong's a in an
// interleaved tessellation sweep (the quiet fit's 40 and 42 were timed in
// blocks, and a loaded machine inflates every coefficient alike: docs/bench.md).
constexpr CostRow kCost[] = {{ShadingModel::Flat, 28, 0.12, 0},
                             {ShadingModel::Gouraud, 29, 0.12, 0},
                             {ShadingModel::Phong, 22, 2.17, 0},
                             {ShadingModel::Hybrid, 492, 1.82, 8.4 - 1.7},
                             {ShadingModel::FastPhong, 384, 0.36, 10.0 - 1.7},
                             {ShadingModel::ReducedNormals, 25, 1.48, 92.4 - 1.7}};

// The error model: mean FLIP over a draw's pixels against Phong in fp64, as a
// power of the angle phi its normals turn across a triangle, fitted (as upper
// envelopes) on the bench's procedural spheres (80 to 327,680 triangles,
// 480x360, n = 40, ks / (kd + ks) = 0.42, 4 point lights): docs/bench.md.
// Hybrid and reduced-normals are never chosen. Hybrid is Gouraud where no
// highlight can fall and Phong where one can, so Gouraud's error bounds its
// own; at that bound Gouraud, cheaper in both terms of the cost model, always
// wins (a tighter, diffuse-only error row was not fitted). Reduced-normals is
// a pass over the whole image, not a per-draw model.
struct ErrorRow {
  ShadingModel model;
  double k, power;
};
constexpr ErrorRow kError[] = {{ShadingModel::Flat, 0.25, 1.0},
                               {ShadingModel::Gouraud, 0.175, 1.25},
                               {ShadingModel::FastPhong, 0.23, 2.0},
                               {ShadingModel::Phong, 0.0, 1.0}};
constexpr double kFittedShininess = 40, kFittedShare = 0.42;
// Where the fit is trusted: specular exponents up to 4 times the fitted one
// (a broader lobe than fitted hides interpolation better: the fitted value then
// over-predicts, which keeps the frame within budget).
constexpr double kMaxShininess = 160;

// The fragment invocations lavapipe runs for a draw (the cost model's F):
// llvmpipe shades whole 2x2 quads, so beyond its covered area a triangle runs
// the quads its edges cut: a band along its perimeter. Fitted (relative least
// squares) on the exact fs_invocations of the procedural spheres, 320 to
// 327,680 triangles at 320x240, 640x480 and 960x720: area + 2.0 x perimeter -
// 1.25 per triangle, within 0.90-1.08x of the measured count on the 18 sphere
// runs and 0.89-1.15x on the 18 torus runs not fitted (docs/bench.md).
constexpr double kInvocationsPerEdgePixel = 2.0, kInvocationsPerTriangle = -1.25;

double max_component(const glm::dvec3& v) { return std::max({v.x, v.y, v.z}); }

// `highlight_seen`: on some visible triangle (a draw where none is seen is
// judged by its diffuse alone, whatever its exponent).
std::string untrusted_reason(const Scene& scene, const Material& m, bool highlight_seen) {
  if (m.has_map(MapSlot::Normal)) return "a normal map (per-vertex models cannot follow it; not fitted)";
  if (m.has_map(MapSlot::Params)) return "a specular/roughness map (not fitted)";
  if (m.alpha_mode == AlphaMode::Blend) return "alpha blending (not fitted)";
  if (highlight_seen && m.lit && max_component(m.specular) > 0 && m.shininess > kMaxShininess)
    return "specular exponent " + std::to_string(int(std::lround(m.shininess))) + " above the fitted range (<= " +
           std::to_string(int(kMaxShininess)) + ")";
  for (const Light& l : scene.lights)
    if (l.type == LightType::Spot) return "a spot light (not fitted)";
  return "";
}

// The projected triangle t of p, when its centre is in the frame: its signed
// area and its perimeter, in pixels.
struct ProjectedTriangle {
  double area = 0, perimeter = 0;
};
std::optional<ProjectedTriangle> projected_triangle(const glm::dmat4& clip, const Primitive& p, size_t t, int width,
                                                    int height) {
  glm::dvec2 s[3];
  for (int k = 0; k < 3; ++k) {
    const glm::dvec4 c = clip * glm::dvec4(glm::dvec3(p.positions[p.indices[3 * t + k]]), 1.0);
    if (c.w <= 1e-9) return std::nullopt;
    s[k] = {(c.x / c.w * 0.5 + 0.5) * width, (c.y / c.w * 0.5 + 0.5) * height};
  }
  const glm::dvec2 centre = (s[0] + s[1] + s[2]) / 3.0;
  if (centre.x < 0 || centre.y < 0 || centre.x > width || centre.y > height) return std::nullopt;
  ProjectedTriangle r;
  r.area = 0.5 * ((s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y));
  r.perimeter = glm::distance(s[0], s[1]) + glm::distance(s[1], s[2]) + glm::distance(s[2], s[0]);
  return r;
}

// Whether triangle t's vertex normals, summed, point to the eye's side of it.
bool faces_eye(const Primitive& p, size_t t, const glm::dvec4& eye) {
  glm::dvec3 n(0.0), c(0.0);
  for (int k = 0; k < 3; ++k) {
    n += glm::dvec3(p.normals[p.indices[3 * t + k]]);
    c += glm::dvec3(p.positions[p.indices[3 * t + k]]) / 3.0;
  }
  return glm::dot(n, glm::dvec3(eye) - eye.w * c) > 0;
}

// phi and the highlight's share over the visible side's triangles (`side`: 0
// counter-clockwise on screen, 1 clockwise, -1 out of the frame).
void add_triangle_terms(const Scene& scene, const Primitive& p, const glm::dvec4& eye, const AutoLighting& lighting,
                        const std::vector<int8_t>& side, int visible, DrawFeatures& f) {
  const Material& m = scene.materials[p.material];
  double phi = 0;
  size_t count = 0, seen = 0;
  for (size_t t = 0; t < side.size(); ++t) {
    if (side[t] != visible) continue;
    glm::dvec3 P[3], N[3];
    for (int k = 0; k < 3; ++k) {
      P[k] = glm::dvec3(p.positions[p.indices[3 * t + k]]);
      N[k] = glm::dvec3(p.normals[p.indices[3 * t + k]]);
    }
    const TriangleTerms terms = triangle_terms(m, scene.lights, eye, lighting, P, N);
    phi += terms.phi();
    seen += terms.highlight_seen ? 1 : 0;
    ++count;
  }
  f.normal_angle = count ? phi / double(count) : 0;
  f.highlight_share = count ? double(seen) / double(count) : 0;
}

}  // namespace

DrawFeatures draw_features(const Scene& scene, const Primitive& p, const Camera& camera, int width, int height,
                           const AutoLighting& lighting) {
  DrawFeatures f;
  f.triangles = p.triangle_count();
  f.vertices = p.positions.size();
  const Material& m = scene.materials[p.material];
  f.shininess = m.shininess;
  const double kd = max_component(m.diffuse), ks = max_component(m.specular);
  f.specular_share = kd + ks > 0 ? ks / (kd + ks) : 0;
  f.colour_varies = !p.colors.empty() || m.has_map(MapSlot::Base) || m.has_map(MapSlot::Emissive) ||
                    m.has_map(MapSlot::Occlusion);
  const glm::dmat4 clip = projection_matrix(camera, double(width) / height) * view_matrix(camera);
  // Both windings apart: the visible side is the one whose triangles cover
  // more of the frame, counting twice those whose normals face the eye (a
  // closed mesh's two sides cover the same area: its front faces the eye; a
  // sheet facing the camera shows all its triangles on one side). Only its
  // triangles are judged.
  const glm::dvec4 eye = homogeneous_eye(camera);
  double area[2] = {0, 0}, score[2] = {0, 0}, edges[2] = {0, 0};
  size_t count[2] = {0, 0};
  std::vector<int8_t> side(f.triangles, -1);
  for (size_t t = 0; t < f.triangles; ++t) {
    const std::optional<ProjectedTriangle> a = projected_triangle(clip, p, t, width, height);
    if (!a) continue;
    const int k = a->area >= 0 ? 0 : 1;
    side[t] = int8_t(k);
    area[k] += std::fabs(a->area);
    edges[k] += a->perimeter;
    score[k] += std::fabs(a->area) * (faces_eye(p, t, eye) ? 2.0 : 1.0);
    ++count[k];
  }
  const int v = score[0] >= score[1] ? 0 : 1;
  const double frame_pixels = double(width) * double(height);
  f.pixels = std::min(area[v], frame_pixels);
  f.triangle_px = count[v] ? area[v] / double(count[v]) : 0;
  f.visible_triangles = count[v];
  f.edge_px = edges[v];
  f.invocations = fragment_invocations(area[v], edges[v], count[v]);
  AutoLighting with_scene = lighting;
  with_scene.environment = lighting.environment || scene.environment != nullptr;
  // A draw no prediction holds for whatever its highlights is not judged (it keeps Phong).
  f.untrusted = untrusted_reason(scene, m, false);
  if (!f.untrusted.empty()) return f;
  add_triangle_terms(scene, p, eye, with_scene, side, v, f);
  f.untrusted = untrusted_reason(scene, m, f.highlight_share > 0);
  return f;
}

double fragment_invocations(double area_px, double edge_px, size_t triangles) {
  // Never below the covered area (the negative per-triangle term on slivers).
  return std::max(area_px, area_px + kInvocationsPerEdgePixel * edge_px + kInvocationsPerTriangle * double(triangles));
}

double predicted_draw_flip(const DrawFeatures& f, ShadingModel model) {
  for (const ErrorRow& e : kError)
    if (e.model == model) {
      // Larger exponents and heavier highlights than fitted: scaled up (narrower
      // lobes show interpolation more); smaller ones keep the fitted value.
      // Where no highlight is seen, the diffuse alone errs: the fitted value.
      const double scale = f.highlight_share > 0 ? std::max(1.0, std::sqrt(f.shininess / kFittedShininess)) *
                                                       std::max(1.0, f.specular_share / kFittedShare)
                                                 : 1.0;
      return std::min(1.0, e.k * std::pow(f.normal_angle, e.power) * scale);
    }
  return 1.0;  // not fitted
}

double predicted_draw_ms(const DrawFeatures& f, ShadingModel model, size_t lights) {
  for (const CostRow& c : kCost)
    if (c.model == model)
      return 1e-6 * (c.a_ns * double(f.vertices) + c.b_ns * f.invocations * double(std::max<size_t>(1, lights)));
  return 0;
}

double model_fixed_ms(ShadingModel model) {
  for (const CostRow& c : kCost)
    if (c.model == model) return c.fixed_ms;
  return 0;
}

namespace {

// The model of each draw and the frame's totals, for the models `allowed`
// (a bit per ShadingModel; Phong always). Greedy: from Phong everywhere
// (predicted error 0), the switch that saves the most time per unit of added
// error, while the frame's predicted mean stays within the budget.
AutoModels greedy_within(const std::vector<std::vector<AutoOption>>& options, unsigned allowed, double budget) {
  AutoModels r;
  r.draws.resize(options.size());
  for (size_t i = 0; i < options.size(); ++i)
    for (const AutoOption& o : options[i])
      if (o.model == ShadingModel::Phong) r.draws[i] = o;
  for (;;) {
    double best_ratio = 0;
    size_t best_draw = 0;
    const AutoOption* best = nullptr;
    for (size_t i = 0; i < options.size(); ++i)
      for (const AutoOption& o : options[i]) {
        if (!(allowed & (1u << unsigned(o.model)))) continue;
        const double saving = r.draws[i].ms - o.ms, extra = o.flip - r.draws[i].flip;
        if (saving <= 0 || r.flip + extra > budget) continue;
        const double ratio = saving / std::max(extra, 1e-12);
        if (ratio > best_ratio) best_ratio = ratio, best_draw = i, best = &o;
      }
    if (!best) break;
    r.flip += best->flip - r.draws[best_draw].flip;
    r.draws[best_draw] = *best;
  }
  unsigned used = 0;
  for (const AutoOption& o : r.draws) used |= 1u << unsigned(o.model), r.draws_ms += o.ms;
  for (const CostRow& c : kCost)
    if (used & (1u << unsigned(c.model))) r.fixed_ms += c.fixed_ms;
  return r;
}

}  // namespace

AutoModels choose_auto_models(const std::vector<std::vector<AutoOption>>& options, double budget) {
  // Every set of models with Phong (the fallback) in it: the greedy within the
  // set, the set's fixed costs added once; the cheapest frame wins (ties: the
  // first, fewer models). 2^5 sets at most, each greedy over the draws.
  std::vector<ShadingModel> offered;
  for (const auto& draw : options)
    for (const AutoOption& o : draw)
      if (o.model != ShadingModel::Phong && std::find(offered.begin(), offered.end(), o.model) == offered.end())
        offered.push_back(o.model);
  std::optional<AutoModels> best;
  for (unsigned set = 0; set < (1u << offered.size()); ++set) {
    unsigned allowed = 1u << unsigned(ShadingModel::Phong);
    for (size_t k = 0; k < offered.size(); ++k)
      if (set & (1u << k)) allowed |= 1u << unsigned(offered[k]);
    AutoModels r = greedy_within(options, allowed, budget);
    if (!best || r.draws_ms + r.fixed_ms < best->draws_ms + best->fixed_ms - 1e-12) best = std::move(r);
  }
  return *best;
}

AutoShading decide_auto_shading(const Scene& scene, const Camera& camera, int width, int height, double budget,
                                const AutoLighting& lighting) {
  const auto start = std::chrono::steady_clock::now();
  AutoShading d;
  d.budget = budget;
  const double frame_pixels = double(width) * double(height);
  const size_t lights = scene.lights.size();
  std::vector<std::vector<AutoOption>> options(scene.primitives.size());
  for (size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const DrawFeatures f = draw_features(scene, p, camera, width, height, lighting);
    DrawChoice c;
    c.draw = p.name;
    c.phi = f.normal_angle;
    c.highlight_share = f.highlight_share;
    c.invocations = f.invocations;
    c.pixels = f.pixels;
    d.phong_ms += predicted_draw_ms(f, ShadingModel::Phong, lights);
    if (!f.untrusted.empty()) {
      c.note = "Phong: no trusted prediction (" + f.untrusted + ")";
      options[i].push_back({ShadingModel::Phong, 0, predicted_draw_ms(f, ShadingModel::Phong, lights)});
    } else {
      for (const ErrorRow& e : kError)
        if (!(e.model == ShadingModel::Flat && f.colour_varies)) {
          options[i].push_back({e.model, predicted_draw_flip(f, e.model) * f.pixels / frame_pixels,
                                predicted_draw_ms(f, e.model, lights)});
        }
    }
    d.draws.push_back(c);
  }
  const AutoModels chosen = choose_auto_models(options, budget);
  for (size_t i = 0; i < d.draws.size(); ++i) {
    d.draws[i].model = chosen.draws[i].model;
    d.draws[i].predicted_flip = chosen.draws[i].flip;
    d.draws[i].predicted_ms = chosen.draws[i].ms;
  }
  d.predicted_flip = chosen.flip;
  d.fixed_ms = chosen.fixed_ms;
  d.predicted_ms = chosen.draws_ms + chosen.fixed_ms;
  d.decide_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return d;
}

void apply_auto_shading(Scene& scene, const AutoShading& decision) {
  std::map<std::pair<uint32_t, ShadingModel>, uint32_t> copies;  // (material, model) -> material index
  std::map<uint32_t, ShadingModel> first;                         // the model a material kept
  for (size_t i = 0; i < scene.primitives.size() && i < decision.draws.size(); ++i) {
    Primitive& p = scene.primitives[i];
    const ShadingModel model = decision.draws[i].model;
    auto kept = first.find(p.material);
    if (kept == first.end()) {
      first[p.material] = model;
      scene.materials[p.material].shading = model;
      continue;
    }
    if (kept->second == model) continue;
    auto [it, fresh] = copies.try_emplace({p.material, model}, uint32_t(scene.materials.size()));
    if (fresh) {
      Material copy = scene.materials[p.material];
      copy.shading = model;
      scene.materials.push_back(copy);
    }
    p.material = it->second;
  }
}

std::optional<ShadingModel> uniform_model(const AutoShading& d) {
  if (d.draws.empty()) return std::nullopt;
  for (const DrawChoice& c : d.draws)
    if (c.model != d.draws[0].model) return std::nullopt;
  return d.draws[0].model;
}

std::string explain(const AutoShading& d) {
  std::string s;
  char line[512];
  for (const DrawChoice& c : d.draws) {
    std::snprintf(line, sizeof line, "%s: %s, predicted FLIP %.3g, %.3g ms (phi %.3g rad, a highlight seen on %.0f%% of its triangles, ~%.0f fragment invocations on %.0f covered pixels)%s%s\n",
                  c.draw.c_str(), to_string(c.model), c.predicted_flip, c.predicted_ms, c.phi, 100 * c.highlight_share,
                  c.invocations, c.pixels,
                  c.note.empty() ? "" : "; ", c.note.c_str());
    s += line;
  }
  std::snprintf(line, sizeof line,
                "auto (budget %.3g): predicted frame FLIP %.3g, %.3g ms with %.3g ms of the models' fixed costs (all "
                "Phong: %.3g ms); decided in %.3g ms\n",
                d.budget, d.predicted_flip, d.predicted_ms, d.fixed_ms, d.phong_ms, d.decide_ms);
  return s + line;
}

}  // namespace vkphong
