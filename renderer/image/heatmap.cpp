#include "image/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "image/atomic_file.h"
#include "image/png.h"
#include "util/error.h"

namespace vkphong {

namespace {

// Control points of an "inferno"-like ramp (perceptually ordered, dark to light).
const unsigned char kRamp[][3] = {{0, 0, 4},      {40, 11, 84},   {101, 21, 110}, {159, 42, 99},
                                  {212, 72, 66},  {245, 125, 21}, {250, 193, 39}, {252, 255, 164}};
constexpr int kRampSize = sizeof(kRamp) / sizeof(kRamp[0]);

// 5x7 glyphs for the legend's numbers: each row is 5 bits, MSB on the left.
struct Glyph {
  char c;
  unsigned char rows[7];
};
const Glyph kFont[] = {
    {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},     {'2', {14, 17, 1, 2, 4, 8, 31}},
    {'3', {31, 2, 4, 2, 1, 17, 14}},     {'4', {2, 6, 10, 18, 31, 2, 2}},    {'5', {31, 16, 30, 1, 1, 17, 14}},
    {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},      {'8', {14, 17, 17, 14, 17, 17, 14}},
    {'9', {14, 17, 17, 15, 1, 2, 12}},   {'.', {0, 0, 0, 0, 0, 12, 12}},     {'e', {0, 0, 14, 17, 31, 16, 14}},
    {'-', {0, 0, 0, 31, 0, 0, 0}},       {'+', {0, 4, 4, 31, 4, 4, 0}},      {'i', {4, 0, 12, 4, 4, 4, 14}},
    {'n', {0, 0, 22, 25, 17, 17, 17}},   {'f', {6, 9, 8, 28, 8, 8, 8}},
};

const Glyph* glyph(char c) {
  for (const auto& g : kFont)
    if (g.c == c) return &g;
  return nullptr;
}

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), px_(size_t(w) * h * 3, 0) {}
  void set(int x, int y, std::array<unsigned char, 3> c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::copy(c.begin(), c.end(), px_.begin() + (size_t(y) * w_ + x) * 3);
  }
  void fill(int x0, int y0, int x1, int y1, std::array<unsigned char, 3> c) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) set(x, y, c);
  }
  void text(int x, int y, const std::string& s) {
    for (char ch : s) {
      if (const Glyph* g = glyph(ch))
        for (int r = 0; r < 7; ++r)
          for (int b = 0; b < 5; ++b)
            if (g->rows[r] & (16 >> b)) set(x + b, y + r, {235, 235, 235});
      x += 6;
    }
  }
  const std::vector<unsigned char>& pixels() const { return px_; }

 private:
  int w_, h_;
  std::vector<unsigned char> px_;
};

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

std::array<unsigned char, 3> heat_colour(double e, double scale_max) {
  if (!std::isfinite(e)) return {0, 255, 255};
  const double t = scale_max > 0 ? std::clamp(e / scale_max, 0.0, 1.0) : (e > 0 ? 1.0 : 0.0);
  const double pos = t * (kRampSize - 1);
  const int i = std::min(int(pos), kRampSize - 2);
  const double f = pos - i;
  std::array<unsigned char, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = (unsigned char)std::lround(kRamp[i][k] + f * (kRamp[i + 1][k] - kRamp[i][k]));
  return c;
}

double heatmap_scale(const CompareResult& r, const HeatmapOptions& options) {
  if (options.scale_max > 0) return options.scale_max;
  double m = 0;
  for (float e : r.pixel_error)
    if (std::isfinite(e)) m = std::max(m, double(e));
  return m > 0 ? m : 1e-6;
}

std::vector<unsigned char> encode_heatmap(const std::string& path, const CompareResult& r, const HeatmapOptions& options) {
  if (r.width <= 0 || r.height <= 0 || r.pixel_error.size() != size_t(r.width) * r.height)
    fail(ErrorKind::Input, "no per-pixel errors to draw in " + path);
  const double scale = heatmap_scale(r, options);
  const int w = std::max(r.width, 96);
  const int bar_top = r.height + 3, bar_h = 8, text_top = bar_top + bar_h + 3;
  const int h = text_top + 7 + 3;
  Canvas canvas(w, h);
  canvas.fill(0, 0, w, h, {40, 40, 40});
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) canvas.set(x, y, heat_colour(r.pixel_error[size_t(y) * r.width + x], scale));
  if (options.ignored && options.ignored->size() == r.pixel_error.size())
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x)
        if ((*options.ignored)[size_t(y) * r.width + x])
          canvas.set(x, y, ((x + y) / 2) % 2 ? std::array<unsigned char, 3>{40, 90, 200} : std::array<unsigned char, 3>{20, 45, 110});
  const int bar_x0 = 2, bar_x1 = w - 2;
  for (int x = bar_x0; x < bar_x1; ++x) {
    const double e = scale * double(x - bar_x0) / double(bar_x1 - 1 - bar_x0);
    canvas.fill(x, bar_top, x + 1, bar_top + bar_h, heat_colour(e, scale));
  }
  if (options.mark > 0 && options.mark <= scale) {
    const int x = bar_x0 + int(std::lround(options.mark / scale * (bar_x1 - 1 - bar_x0)));
    canvas.fill(x, bar_top - 2, x + 1, bar_top + bar_h + 2, {255, 255, 255});
  }
  canvas.text(bar_x0, text_top, "0");
  const std::string top = label(scale);
  canvas.text(bar_x1 - int(top.size()) * 6 + 1, text_top, top);
  return encode_png_rgb8(path, w, h, canvas.pixels());
}

void write_heatmap(const std::string& path, const CompareResult& r, const HeatmapOptions& options) {
  write_bytes_atomically(path, encode_heatmap(path, r, options));
}

}  // namespace vkphong
