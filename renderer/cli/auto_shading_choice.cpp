#include "cli/auto_shading_choice.h"

#include "frame/frame_renderer.h"

namespace vkphong::cli {

std::optional<AutoShading> choose_auto_shading(Scene& scene, RenderSettings& settings, std::optional<double> budget) {
  if (!budget) return std::nullopt;
  int width = settings.width, height = settings.height;
  if (width <= 0 || height <= 0) default_image_size(scene, settings.camera, width, height);
  const Camera camera = choose_camera(scene, settings.camera, width, height, nullptr);
  AutoShading d = decide_auto_shading(scene, camera, width, height, *budget,
                                      AutoLighting{settings.environment != nullptr, settings.specular});
  apply_auto_shading(scene, d);
  settings.shading = uniform_model(d);
  return d;
}

nlohmann::json auto_shading_json(const AutoShading& d) {
  nlohmann::json draws = nlohmann::json::array();
  for (const DrawChoice& c : d.draws)
    draws.push_back({{"draw", c.draw},
                     {"shading", to_string(c.model)},
                     {"predicted_flip", c.predicted_flip},
                     {"predicted_ms", c.predicted_ms},
                     {"fallback", c.note.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.note)}});
  return {{"error_budget", d.budget},     {"predicted_flip", d.predicted_flip}, {"predicted_ms", d.predicted_ms},
          {"fixed_ms", d.fixed_ms},       {"all_phong_ms", d.phong_ms},   {"decide_ms", d.decide_ms},           {"draws", draws}};
}

}  // namespace vkphong::cli
