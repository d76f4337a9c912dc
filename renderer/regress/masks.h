// A regress case's mask (manifest key "mask", in "defaults" or a case): the
// pixels that are not compared. Rectangles [x, y, w, h] (pixels, row 0 at the
// top, clipped to the image) and/or a PNG of the case's size in which a pixel
// whose R, G or B is nonzero is ignored (black: compared; alpha not read).
// Masked pixels count in no figure: idiff's failing pixels and their share,
// the percentile check and FLIP's statistics are taken over the rest. The
// heatmap shows them hatched in blue (the report's error map). Format in
// docs/regression.md.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/compare.h"
#include "image/flip_compare.h"
#include "image/image.h"

namespace vkphong::regress {

struct MaskSpec {
  std::vector<std::array<int, 4>> rects;  // x, y, w, h
  std::string image;                      // resolved path of the mask PNG; "" none
  std::string image_as_written;
  bool empty() const { return rects.empty() && image.empty(); }
};

// {"rects": [[x, y, w, h], ...], "image": "mask.png"} (either or both), paths
// relative to `dir`. Error(Input) "<file>: <where>.rects[1]: ..." for bad values.
MaskSpec read_mask(const nlohmann::json& obj, const std::string& file, const std::string& where,
                   const std::string& dir);

// 1 per ignored pixel, width * height, row 0 at the top. Error(Input) when the
// mask PNG cannot be read or its size is not width x height.
std::vector<unsigned char> mask_pixels(const MaskSpec& spec, int width, int height);

// `fresh` takes `golden`'s values at the ignored pixels (sizes and channels
// as they are; a mismatch is left for compare_images to report).
void hide_masked(const std::vector<unsigned char>& ignored, const Image& golden, Image& fresh);

// idiff's figures over the compared pixels only: the failing and warning
// shares relative to them, the verdict decided again.
void discount_masked(const std::vector<unsigned char>& ignored, const CompareThresholds& t, CompareResult& r);

// FLIP's map zeroed at the ignored pixels (errors the filters carry across the
// mask's edge), its statistics and verdict taken over the compared pixels.
void discount_masked(const std::vector<unsigned char>& ignored, const FlipThresholds& t, FlipComparison& f);

}  // namespace vkphong::regress
