// LDR-FLIP's one pass, shared by ldr_flip and hdr_flip (flip.h): the error of
// the pair as displayed, max'd into an error map (HDR-FLIP keeps the largest
// error over its exposures without a copy of the images per exposure).
#pragma once

#include <vector>

#include "image/flip.h"

namespace vkphong::flip {

// How the linear input is displayed before LDR-FLIP: clamped to [0, 1], after
// scaling by `scale` (2^exposure) and the ACES tone map when `enabled`.
struct ToneMapStep {
  bool enabled = false;
  float scale = 1;
};

// worst[p] = max(worst[p], LDR-FLIP error at p); worst has width * height values.
void ldr_flip_max_into(const RgbView& reference, const RgbView& test, float ppd, const ToneMapStep& step,
                       std::vector<float>& worst);

}  // namespace vkphong::flip
