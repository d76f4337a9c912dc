// What the bench compares each run's image with (error_metrics.h), rendered
// once per scene variant.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/scene_variants.h"
#include "frame/frame_renderer.h"
#include "image/image.h"
#include "scene/camera.h"
#include "shading/render_settings.h"

namespace vkphong::bench {

// (name, image) pairs; the first is the primary reference ("error" in the JSON).
using ReferenceImages = std::vector<std::pair<std::string, Image>>;

// The references a variant's images are compared with, once per variant: the
// mesh reference (fp64 Phong into RGBA32F, one sample, whatever is benched),
// and before it the exact sphere where the scene is one (without an
// environment, which it does not model). Sets *camera.
ReferenceImages references_of(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base,
                              std::optional<SpecularModel> specular, Camera* camera);

}  // namespace vkphong::bench
