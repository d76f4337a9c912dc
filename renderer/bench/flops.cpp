#include "bench/flops.h"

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

}  // namespace

// The model's cost terms (kShadingModels) applied to the frame's counts.
double estimate_flops(ShadingModel model, uint64_t vs, uint64_t fs, size_t lights, uint64_t gs,
                      uint64_t lit_pixels) {
  const double per_evaluation = kFlopsPerEvaluation + kFlopsPerLight * double(lights);
  const ShadingCost& c = shading_model_info(model).cost;
  const double evaluations =
      c.vertex * double(vs) + c.fragment * double(fs) + c.primitive * double(gs) + c.lit_pixel * double(lit_pixels);
  return evaluations * per_evaluation + c.quadratic_fragment * double(fs) * kFlopsPerQuadraticFragment;
}

}  // namespace vkphong::bench
