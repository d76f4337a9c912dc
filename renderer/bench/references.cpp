#include "bench/references.h"

#include "bench/exact_sphere.h"
#include "frame/prepared_frame.h"

namespace vkphong::bench {

ReferenceImages references_of(FrameRenderer& renderer, const SceneVariant& v, const RenderSettings& base,
                              std::optional<SpecularModel> specular, Camera* camera) {
  ReferenceImages references;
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

}  // namespace vkphong::bench
