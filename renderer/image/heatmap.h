// The error of a comparison as a colour map (PNG), with a legend of its scale
// under the image: a colour bar from 0 to the scale's top, labelled with both
// ends, and a white tick at the fail threshold when it lies on the bar.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "image/compare.h"

namespace vkphong {

struct HeatmapOptions {
  double scale_max = 0;  // error shown as the top colour; <= 0: the largest finite error (1e-6 if none)
  double mark = 0;       // a tick at this error on the legend bar; <= 0: none
  // Pixels not compared (a regress mask), width * height, nonzero = ignored:
  // hatched in two blues, so that the map shows where nothing was judged.
  const std::vector<unsigned char>* ignored = nullptr;
};

// The colour (sRGB 8-bit) of an error `e` on a scale whose top is `scale_max`:
// black at 0 through purple, red and orange to pale yellow at the top and
// above; cyan for NaN or infinite errors (a non-finite mismatch).
std::array<unsigned char, 3> heat_colour(double e, double scale_max);

// The scale top write_heatmap uses for `r` and `options`.
double heatmap_scale(const CompareResult& r, const HeatmapOptions& options);

// Writes the heatmap of r.pixel_error (width at least 96 pixels so the legend
// fits; narrower images are padded on the right), atomically.
void write_heatmap(const std::string& path, const CompareResult& r, const HeatmapOptions& options);
// The same bytes, for an OutputSet (atomic_file.h); `path` names it in messages.
std::vector<unsigned char> encode_heatmap(const std::string& path, const CompareResult& r, const HeatmapOptions& options);

}  // namespace vkphong
