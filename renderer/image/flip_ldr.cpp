// LDR-FLIP: colour pipeline (spatial filtering in YCxCz by the contrast
// sensitivity functions, then the Hunt-adjusted HyAB distance in CIELAB) and
// feature pipeline (edges and points of the achromatic channel), combined as
// colour^(1 - feature). Both convolutions are separable and run on planar rows
// of floats (the loops over x vectorise), a row per job on every core.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "image/flip.h"
#include "image/flip_color.h"
#include "image/flip_ldr.h"
#include "util/error.h"
#include "util/parallel.h"

namespace vkphong::flip {
namespace {

// FLIP's constants (the paper's q_c, p_c, p_t, q_f).
constexpr float kColourExponent = 0.7f, kColourCut = 0.4f, kColourCutMapped = 0.95f, kFeatureExponent = 0.5f;

// The horizontally filtered planes of one image: the four spatial channels
// (Y, Cx, and blue-yellow's two factors) and the three feature responses
// (1st and 2nd x-derivative, Gaussian) of the normalised achromatic channel.
// A plane of floats that is not zeroed when it grows: every value is written before it is read.
class Plane {
 public:
  void reserve(size_t n) {
    if (n > size_) data_.reset(new float[n]), size_ = n;
  }
  float* data() { return data_.get(); }
  const float* data() const { return data_.get(); }

 private:
  std::unique_ptr<float[]> data_;
  size_t size_ = 0;
};

struct HorizontalPlanes {
  Plane y, cx, cz1, cz2, d1, d2, g;
  // Grows only: HDR-FLIP's exposures and bench's frames reuse the pages
  // (zeroing and faulting in ~110 MB per 1080p pass cost more than filtering).
  void reserve_pixels(size_t n) {
    for (Plane* p : {&y, &cx, &cz1, &cz2, &d1, &d2, &g}) p->reserve(n);
  }
};

struct Kernels {
  SpatialFilters spatial;
  FeatureFilters feature;
  int pad = 0;  // the larger radius: the row buffers' margin on each side
};

float clamp01(float v) { return std::min(std::max(v, 0.0f), 1.0f); }

// dst[x] = sum_k w[k] src[x + offset + k], for x in [0, width).
// The first tap assigns (no zero fill: a memset call per row and plane cost
// more than the multiply-adds of a tap).
void convolve_row(const float* src, int offset, const std::vector<float>& w, float* dst, int width) {
  const float w0 = w[0];
  const float* s0 = src + offset;
  for (int x = 0; x < width; ++x) dst[x] = w0 * s0[x];
  for (size_t k = 1; k < w.size(); ++k) {
    const float wk = w[k];
    const float* s = src + offset + int(k);
    for (int x = 0; x < width; ++x) dst[x] += wk * s[x];
  }
}

// One row of an image in YCxCz (and the achromatic channel normalised to
// [0, 1] for the feature filters), with clamp-to-edge margins of `pad`.
struct PaddedRow {
  std::vector<float> y, cx, cz, yn;
  explicit PaddedRow(size_t n) : y(n), cx(n), cz(n), yn(n) {}
};

// The value LDR-FLIP sees: clamped, after HDR-FLIP's exposure and tone map if any.
float displayed(float v, const ToneMapStep& step) { return clamp01(step.enabled ? aces_tone_map(v * step.scale) : v); }

void load_row(const RgbImage& im, int row, int pad, const ToneMapStep& step, PaddedRow& out) {
  const int w = im.width;
  for (int i = 0; i < w + 2 * pad; ++i) {
    const int x = std::min(std::max(i - pad, 0), w - 1);
    const float* p = &im.rgb[(size_t(row) * w + x) * 3];
    const Colour c = xyz_to_ycxcz(linear_rgb_to_xyz({displayed(p[0], step), displayed(p[1], step), displayed(p[2], step)}));
    out.y[i] = c.x;
    out.cx[i] = c.y;
    out.cz[i] = c.z;
    out.yn[i] = (c.x + 16.0f) / 116.0f;
  }
}

void filter_rows_horizontally(const RgbImage& im, const Kernels& k, const ToneMapStep& step, HorizontalPlanes& h) {
  const int w = im.width;
  parallel_for(size_t(im.height), [&](size_t row) {
    PaddedRow r(size_t(w + 2 * k.pad));
    load_row(im, int(row), k.pad, step, r);
    const size_t at = row * size_t(w);
    const int so = k.pad - k.spatial.radius, fo = k.pad - k.feature.radius;
    convolve_row(r.y.data(), so, k.spatial.y, h.y.data() + at, w);
    convolve_row(r.cx.data(), so, k.spatial.cx, h.cx.data() + at, w);
    convolve_row(r.cz.data(), so, k.spatial.cz1, h.cz1.data() + at, w);
    convolve_row(r.cz.data(), so, k.spatial.cz2, h.cz2.data() + at, w);
    convolve_row(r.yn.data(), fo, k.feature.d1, h.d1.data() + at, w);
    convolve_row(r.yn.data(), fo, k.feature.d2, h.d2.data() + at, w);
    convolve_row(r.yn.data(), fo, k.feature.gauss, h.g.data() + at, w);
  });
}

// A vertical strip of columns [x0, x0 + n): the vertical pass walks it top to
// bottom, so the rows under the kernels stay in cache from one row to the next.
struct Strip {
  int x0, n;
};
constexpr int kStripWidth = 128;

// dst[i] = sum_k w[k] plane[clamp(row + k - radius)][x0 + i] (the first tap assigns).
void convolve_column(const Plane& plane, int width, int height, int row, const Strip& strip,
                     const std::vector<float>& w, float* dst) {
  const int radius = int(w.size() / 2);
  const auto row_of = [&](size_t k) {
    const int yy = std::min(std::max(row + int(k) - radius, 0), height - 1);
    return plane.data() + size_t(yy) * size_t(width) + size_t(strip.x0);
  };
  const float w0 = w[0];
  const float* s0 = row_of(0);
  for (int i = 0; i < strip.n; ++i) dst[i] = w0 * s0[i];
  for (size_t k = 1; k < w.size(); ++k) {
    const float wk = w[k];
    const float* s = row_of(k);
    for (int i = 0; i < strip.n; ++i) dst[i] += wk * s[i];
  }
}

// One row of one image filtered in both directions: spatially filtered YCxCz,
// edge and point responses' magnitudes.
struct FilteredRow {
  std::vector<float> y, cx, cz1, cz2, dx, ddx, dy, ddy;
  explicit FilteredRow(size_t n) : y(n), cx(n), cz1(n), cz2(n), dx(n), ddx(n), dy(n), ddy(n) {}
};

void filter_row_vertically(const HorizontalPlanes& h, const Kernels& k, int width, int height, int row,
                           const Strip& s, FilteredRow& f) {
  convolve_column(h.y, width, height, row, s, k.spatial.y, f.y.data());
  convolve_column(h.cx, width, height, row, s, k.spatial.cx, f.cx.data());
  convolve_column(h.cz1, width, height, row, s, k.spatial.cz1, f.cz1.data());
  convolve_column(h.cz2, width, height, row, s, k.spatial.cz2, f.cz2.data());
  convolve_column(h.d1, width, height, row, s, k.feature.gauss, f.dx.data());
  convolve_column(h.d2, width, height, row, s, k.feature.gauss, f.ddx.data());
  convolve_column(h.g, width, height, row, s, k.feature.d1, f.dy.data());
  convolve_column(h.g, width, height, row, s, k.feature.d2, f.ddy.data());
}

// The filtered colour, back to linear RGB, clamped, to Hunt-adjusted CIELAB.
Colour perceived(const FilteredRow& f, int x) {
  const Colour rgb = xyz_to_linear_rgb(ycxcz_to_xyz({f.y[x], f.cx[x], f.cz1[x] + f.cz2[x]}));
  return hunt_adjusted(xyz_to_lab(linear_rgb_to_xyz({clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)})));
}

struct ColourScale {
  float cmax, pccmax;
};

// HyAB^qc mapped to [0, 1]: [0, pc cmax) linearly onto [0, pt), the rest onto [pt, 1].
float colour_error(const FilteredRow& r, const FilteredRow& t, int x, const ColourScale& s) {
  const float d = std::pow(hyab(perceived(r, x), perceived(t, x)), kColourExponent);
  if (d < s.pccmax) return d * kColourCutMapped / s.pccmax;
  return kColourCutMapped + (d - s.pccmax) / (s.cmax - s.pccmax) * (1.0f - kColourCutMapped);
}

float feature_error(const FilteredRow& r, const FilteredRow& t, int x) {
  const float edge_r = std::sqrt(r.dx[x] * r.dx[x] + r.dy[x] * r.dy[x]);
  const float edge_t = std::sqrt(t.dx[x] * t.dx[x] + t.dy[x] * t.dy[x]);
  const float point_r = std::sqrt(r.ddx[x] * r.ddx[x] + r.ddy[x] * r.ddy[x]);
  const float point_t = std::sqrt(t.ddx[x] * t.ddx[x] + t.ddy[x] * t.ddy[x]);
  const float largest = std::max(std::fabs(edge_r - edge_t), std::fabs(point_r - point_t));
  return std::pow(largest / std::sqrt(2.0f), kFeatureExponent);
}

void check_pair(const RgbImage& reference, const RgbImage& test, float ppd) {
  if (!(ppd > 0) || !std::isfinite(ppd)) fail(ErrorKind::Usage, "FLIP: pixels per degree must be a number > 0");
  for (const RgbImage* im : {&reference, &test})
    if (im->width <= 0 || im->height <= 0 || im->rgb.size() != size_t(im->width) * size_t(im->height) * 3)
      fail(ErrorKind::Input, "FLIP: an image is empty or malformed");
  if (reference.width != test.width || reference.height != test.height)
    fail(ErrorKind::Input, "FLIP: different sizes: " + std::to_string(reference.width) + "x" +
                               std::to_string(reference.height) + " vs " + std::to_string(test.width) + "x" +
                               std::to_string(test.height));
}

}  // namespace

void ldr_flip_max_into(const RgbImage& reference, const RgbImage& test, float ppd, const ToneMapStep& step,
                       std::vector<float>& worst) {
  check_pair(reference, test, ppd);
  Kernels k{spatial_filters(ppd), feature_filters(ppd), 0};
  k.pad = std::max(k.spatial.radius, k.feature.radius);
  const int w = reference.width, h = reference.height;
  const size_t n = size_t(w) * size_t(h);
  if (worst.size() != n) fail(ErrorKind::Input, "FLIP: error map of the wrong size");
  // This thread's planes, named by reference: the worker threads must not see their own (empty) thread_locals.
  static thread_local HorizontalPlanes reference_planes, test_planes;
  HorizontalPlanes &hr = reference_planes, &ht = test_planes;
  hr.reserve_pixels(n);
  ht.reserve_pixels(n);
  filter_rows_horizontally(reference, k, step, hr);
  filter_rows_horizontally(test, k, step, ht);
  const float cmax = max_colour_distance(kColourExponent);
  const ColourScale scale{cmax, kColourCut * cmax};
  const int strips = (w + kStripWidth - 1) / kStripWidth;
  parallel_for(size_t(strips), [&](size_t i) {
    const Strip s{int(i) * kStripWidth, std::min(kStripWidth, w - int(i) * kStripWidth)};
    FilteredRow fr{size_t(s.n)}, ft{size_t(s.n)};
    for (int row = 0; row < h; ++row) {
      filter_row_vertically(hr, k, w, h, row, s, fr);
      filter_row_vertically(ht, k, w, h, row, s, ft);
      float* out = &worst[size_t(row) * size_t(w) + size_t(s.x0)];
      for (int x = 0; x < s.n; ++x)
        out[x] = std::max(out[x], std::pow(colour_error(fr, ft, x, scale), 1.0f - feature_error(fr, ft, x)));
    }
  });
}

std::vector<float> ldr_flip(const RgbImage& reference, const RgbImage& test, float ppd) {
  std::vector<float> error(size_t(std::max(0, reference.width)) * size_t(std::max(0, reference.height)), 0.0f);
  ldr_flip_max_into(reference, test, ppd, ToneMapStep{}, error);
  return error;
}

}  // namespace vkphong::flip
