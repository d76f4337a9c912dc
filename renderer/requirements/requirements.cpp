#include "requirements/requirements.h"

#include "shaders/gpu_types.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "scene/normals.h"
#include "scene/primitive_shading.h"

namespace vkphong {

namespace {

// Per shading model: the primitives' reasons for it, and the materials of each.
using ShadingReasons = std::map<ShadingModel, std::map<std::string, std::set<std::string>>>;

void analyse_lights(const Scene& scene, SceneRequirements& r) {
  for (const Light& l : scene.lights) {
    const LightTypeInfo& type = light_type_info(l.type);
    ++r.lights[size_t(l.type)];
    if (type.attenuated) {
      if (l.custom_attenuation) r.custom_attenuation = true;
      else if (l.range > 0.0) r.range_window = true;
      else r.inverse_square = true;
    }
    if (type.cone) (l.spot_exponent ? r.warn_spot : r.smooth_spot) = true;
  }
}

// Why a primitive got `model`, in the words `info` prints.
std::string shading_reason(const Primitive& p, const Material& m, ShadingModel model, const RenderSettings& settings) {
  const ShadingModel asked = requested_shading(m, settings.shading);
  if (asked != model && p.topology != Topology::Triangles)
    return "points and lines (whole triangles only in " + std::string(to_string(asked)) + ")";
  if (asked != model) return "reduced-normals' forward fallback for per-texel maps";
  return settings.shading ? "--shading" : m.shading ? "extras.shading" : "the default";
}

// The terms a drawn material switches on.
void analyse_material(const Material& m, const RenderSettings& settings, SceneRequirements& r) {
  if (m.emission != glm::dvec3(0.0)) r.emission = true;
  if (m.double_sided) r.double_sided = true;
  for (const MapSlotInfo& map : kMapSlots) r.uses(map.slot) |= m.has_map(map.slot);
  (m.alpha_mode == AlphaMode::Mask ? r.alpha_mask : m.alpha_mode == AlphaMode::Blend ? r.alpha_blend : r.alpha_opaque) = true;
  if (!m.lit) {
    r.constant_materials = true;
    return;
  }
  if (m.specular_model != SpecularModel::None && m.specular != glm::dvec3(0.0)) {
    const SpecularModel used = settings.specular ? *settings.specular : m.specular_model;
    (used == SpecularModel::Phong ? r.phong_specular : r.blinn_specular) = true;
    if (m.schlick_weight) r.schlick = true;
  }
  if (m.transmission != glm::dvec3(0.0)) r.transmission = true;
}

std::vector<std::string> reason_lines(const ShadingReasons& why) {
  std::vector<std::string> lines;
  for (const auto& [model, sources] : why) {
    std::string line = std::string(to_string(model)) + ":";
    for (const auto& [source, materials] : sources) {
      line += " " + source + " (" + std::to_string(materials.size()) + " material" + (materials.size() == 1 ? "" : "s");
      if (materials.size() == 1) line += " \"" + *materials.begin() + "\"";
      line += ")";
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

SceneRequirements analyse(const Scene& scene, const RenderSettings& settings) {
  SceneRequirements r;
  r.aov = settings.aov;
  r.uber = settings.uber;
  r.precision = settings.precision;
  r.ambient = scene.ambient != glm::dvec3(0.0);
  {  // an unset size is vkphong's default order of magnitude (1080p); only a threshold reads it
    const double pixels = settings.width > 0 && settings.height > 0 ? double(settings.width) * settings.height
                                                                    : 1920.0 * 1080.0;
    r.pixels_per_triangle = pixels / double(std::max<size_t>(scene.triangle_count(), 1));
  }
  r.default_lights = scene.default_lights;
  analyse_lights(scene, r);
  std::set<ShadingModel> models;
  std::set<int> textures;
  std::map<std::tuple<ShadingModel, bool, Topology>, std::set<uint32_t>> draws;
  std::set<uint32_t> bakeable;
  ShadingReasons why;
  for (const Primitive& p : scene.primitives) {
    if (p.indices.empty()) continue;
    const Material& m = scene.materials[p.material];
    const ShadingModel model = shading_of(scene, p, settings.shading);
    models.insert(model);
    draws[{model, m.alpha_mode == AlphaMode::Blend, p.topology}].insert(p.material);
    if (!p.instances.empty()) r.instancing = true;
    if (p.skin) r.skinning = true;
    if (shading_model_info(model).baked_constants) bakeable.insert(p.material);
    if (!r.normal_fallback && can_interpolate_to_zero(p)) r.normal_fallback = true;  // one primitive decides
    why[model][shading_reason(p, m, model, settings)].insert(m.name);
    if (!p.colors.empty()) r.vertex_colors = true;
    if (p.generated_normals) r.generated_normals = true;
    if (m.has_map(MapSlot::Base)) textures.insert(m.map(MapSlot::Base).texture);
    analyse_material(m, settings, r);
  }
  r.environment = settings.environment != nullptr;
  r.environment_layers = settings.environment_layers && settings.aov && r.environment;
  r.shading_models.assign(models.begin(), models.end());
  const bool deferred = std::any_of(models.begin(), models.end(), [](ShadingModel m) {
    return shading_model_info(m).stage == LightingStage::Deferred;
  });
  r.beauty = deferred                                     ? BeautyLayout::Rgba
             : r.alpha_blend || settings.samples > 1 ? BeautyLayout::Planes
                                                          : BeautyLayout::CoveragePlanes;
  r.textures = uint32_t(textures.size());
  for (const auto& [kind, materials] : draws)
    r.draws.push_back({std::get<0>(kind), std::get<1>(kind), std::vector<uint32_t>(materials.begin(), materials.end()),
                       std::get<2>(kind)});
  r.bakeable_materials = uint32_t(bakeable.size());
  r.max_baked_materials = std::min(settings.max_baked_materials, SceneRequirements::kMaxBakedMaterials);
  // MSAA lights a partly covered pixel at its centre, which may lie outside the
  // triangle: the interpolation weights are no longer all >= 0.
  if (settings.samples > 1) r.normal_fallback = true;
  r.reasons = reason_lines(why);
  return r;
}

Specialization SceneRequirements::specialization() const {
  if (uber) {  // every term; the instances are geometry, not a term: as the scene has them
    Specialization s;
    s.instancing = instancing;
    s.skinning = skinning;  // geometry too
    s.environment_layers = environment_layers;
    return s;
  }
  Specialization s(*this);  // the features as found; the rest from the finer findings
  s.specular = phong_specular || blinn_specular;
  s.alpha_modes = alpha_mask || alpha_blend;
  s.lights_in_uniform = std::accumulate(lights.begin(), lights.end(), 0u) <= gpu::kMaxUniformLights;
  // Flat varyings cost per vertex and per triangle (lavapipe stores every output
  // in every vertex and sets each up per triangle); uniform loads cost ~18
  // instructions per dword per 8 fragments. Measured (docs/peers.md): faster from
  // ~100 pixels per triangle (glmark2's cat 144: 0.88x), even at ~30 (bunny),
  // 1.45x slower at 1 (sphere:2000000 at 1080p).
  s.flat_constants = pixels_per_triangle >= 32.0;
  // Constants instead of either, at the price of a pipeline per material
  // (RenderSettings::max_baked_materials says how many are worth it).
  s.baked_constants = bakeable_materials > 0 && bakeable_materials <= max_baked_materials;
  s.environment_layers = environment_layers;
  return s;
}

std::vector<PipelineVariant> SceneRequirements::pipeline_variants() const {
  std::vector<PipelineVariant> v;
  const Specialization s = specialization();
  for (const DrawGroup& g : draws) {
    if (!(s.baked_constants && shading_model_info(g.model).baked_constants)) {
      Specialization plain = s;
      plain.baked_constants = false;
      plain.points = g.topology == Topology::Points;
      v.push_back({g.model, precision, aov, plain, g.blend, std::nullopt, beauty, g.topology});
      continue;
    }
    Specialization baked = s;
    baked.flat_constants = false;
    baked.points = g.topology == Topology::Points;
    for (uint32_t m : g.materials) v.push_back({g.model, precision, aov, baked, g.blend, m, beauty, g.topology});
  }
  return v;
}

std::vector<PipelineVariant> SceneRequirements::render_pipeline_variants() const {
  std::vector<PipelineVariant> v = pipeline_variants();
  if (aov && environment && !environment_layers) {
    SceneRequirements second = *this;
    second.environment_layers = true;
    for (PipelineVariant& p : second.pipeline_variants()) v.push_back(std::move(p));
  }
  return v;
}

const char* SceneRequirements::per_draw_values(ShadingModel model) const {
  const Specialization s = specialization();
  const ShadingModelInfo& m = shading_model_info(model);
  if (s.baked_constants && m.baked_constants) return "baked constants";
  if (s.flat_constants && m.flat_constants_fragment) return "flat varyings";
  return "uniform loads";
}

namespace {

const char* yes(bool b) { return b ? "yes" : "no"; }

std::vector<std::string> alpha_modes(const SceneRequirements& r) {
  std::vector<std::string> out;
  if (r.alpha_opaque) out.push_back("OPAQUE");
  if (r.alpha_mask) out.push_back("MASK");
  if (r.alpha_blend) out.push_back("BLEND");
  return out;
}

}  // namespace

std::string describe(const SceneRequirements& r) {
  char buf[1024];
  std::string out;
  std::string modes;
  for (const std::string& m : alpha_modes(r)) modes += (modes.empty() ? "" : ", ") + m;
  if (modes.empty()) modes = "none";
  std::string counts;  // ", 1 directional, 0 point, 0 spot"
  for (const LightTypeInfo& t : kLightTypes) counts += ", " + std::to_string(r.lights[size_t(t.type)]) + " " + t.name;
  std::string maps;  // "params no, emissive yes, ..." (the base colour's are counted as textures)
  for (const MapSlotInfo& map : kMapSlots)
    if (map.slot != MapSlot::Base) maps += std::string(maps.empty() ? "" : ", ") + map.key + " " + yes(r.uses(map.slot));
  std::snprintf(buf, sizeof buf,
                "lights: %s%s\n"
                "attenuation: inverse square %s, range window %s, custom %s\n"
                "spot models: smooth %s, Warn %s\n"
                "specular: Phong %s, Blinn %s, Schlick W(theta) %s\n"
                "transmission %s, emission %s, ambient %s, CONSTANT materials %s\n"
                "vertex colours %s, double-sided %s, generated normals %s, textures %u, alpha modes %s\n"
                "material maps: %s\n"
                "precision %s, AOVs %s, environment light %s\n",
                r.default_lights ? "vkphong's default rig" : "the scene's", counts.c_str(), yes(r.inverse_square), yes(r.range_window),
                yes(r.custom_attenuation), yes(r.smooth_spot), yes(r.warn_spot), yes(r.phong_specular),
                yes(r.blinn_specular), yes(r.schlick), yes(r.transmission), yes(r.emission), yes(r.ambient),
                yes(r.constant_materials), yes(r.vertex_colors), yes(r.double_sided), yes(r.generated_normals),
                r.textures, modes.c_str(), maps.c_str(), to_string(r.precision), yes(r.aov), yes(r.environment));
  out += buf;
  out += "shading models in use:\n";
  for (const std::string& reason : r.reasons) out += "  " + reason + "\n";
  out += "pipelines a render builds:\n";
  for (const PipelineVariant& v : r.render_pipeline_variants()) {
    out += "  " + v.name() + ":";
    for (const Specialization::Constant& c : v.specialization.constants())
      if (c.name != "uber") out += " " + c.name + "=" + std::to_string(c.value);
    out += "\n";
  }
  return out;
}

std::string to_json(const SceneRequirements& r, const Scene& scene) {
  nlohmann::ordered_json j;
  j["vertices"] = scene.vertex_count();
  j["triangles"] = scene.triangle_count();
  j["lines"] = scene.count_of(Topology::Lines);
  j["points"] = scene.count_of(Topology::Points);
  j["instancing"] = {{"primitives", scene.instanced_primitive_count()}, {"instances", scene.instance_count()}};
  j["lights"] = {{"source", r.default_lights ? "default" : "scene"}};
  for (const LightTypeInfo& t : kLightTypes) j["lights"][t.name] = r.lights[size_t(t.type)];
  j["attenuation"] = {{"inverse_square", r.inverse_square}, {"range_window", r.range_window}, {"custom", r.custom_attenuation}};
  j["spot_models"] = {{"smooth", r.smooth_spot}, {"warn", r.warn_spot}};
  j["terms"] = {{"phong_specular", r.phong_specular}, {"blinn_specular", r.blinn_specular}, {"schlick", r.schlick},
                {"transmission", r.transmission},     {"emission", r.emission},             {"ambient", r.ambient},
                {"constant_materials", r.constant_materials}};
  j["vertex_colors"] = r.vertex_colors;
  j["environment"] = r.environment;
  j["double_sided"] = r.double_sided;
  j["generated_normals"] = r.generated_normals;
  j["textures"] = r.textures;
  j["alpha_modes"] = alpha_modes(r);
  j["material_maps"] = nlohmann::ordered_json::object();
  for (const MapSlotInfo& map : kMapSlots)
    if (map.slot != MapSlot::Base) j["material_maps"][map.key] = r.uses(map.slot);
  j["precision"] = to_string(r.precision);
  j["aov"] = r.aov;
  j["pipelines"] = nlohmann::ordered_json::array();
  for (const PipelineVariant& v : r.render_pipeline_variants()) {
    std::string reason;  // the text after "model: " of its line in r.reasons
    for (const std::string& line : r.reasons)
      if (line.rfind(std::string(to_string(v.model)) + ":", 0) == 0) {
        reason = line.substr(line.find(':') + 2);
        break;
      }
    nlohmann::ordered_json constants = nlohmann::ordered_json::object();
    for (const Specialization::Constant& c : v.specialization.constants()) constants[c.name] = c.value;
    j["pipelines"].push_back({{"shading", to_string(v.model)}, {"name", v.name()}, {"reason", reason},
                              {"specialization", constants}});
  }
  // The file's animations (docs/scene-format.md, "Animations, skins and morph targets") and the pose drawn.
  j["animations"] = nlohmann::ordered_json::array();
  for (const AnimationSummary& a : scene.animations)
    j["animations"].push_back({{"name", a.name}, {"start", a.start}, {"end", a.end}, {"duration", a.end - a.start},
                               {"channels", a.channels}, {"targets", a.targets}});
  j["pose"] = scene.pose.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scene.pose);
  // Material names are the user's bytes: invalid UTF-8 is replaced, not passed on as invalid JSON.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace vkphong
