// LDR-FLIP: colour pipeline (spatial filtering in YCxCz by the contrast
// sensitivity functions, then the Hunt-adjusted HyAB distance in CIELAB) and
// feature pipeline (edges and points of the achromatic channel), combined as
// colour^(1 - feature). Both convolutions are separable and run on planar rows
// of floats (the loops over x vectorise). The image is cut into vertical
// strips, a strip per job on every core; a strip is walked top to bottom and
// keeps only the last 2 r + 1 horizontally filtered rows (a ring), so no
// full-image temporary is made and what the kernels read stays in cache.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "image/flip.h"
#include "image/flip_color.h"
#include "image/flip_convolve.h"
#include "image/flip_ldr.h"
#include "util/error.h"
#include "util/parallel.h"
#include "util/huge_pages.h"

namespace vkphong::flip {
namespace {

// FLIP's constants (the paper's q_c, p_c, p_t, q_f).
constexpr float kColourExponent = 0.7f, kColourCut = 0.4f, kColourCutMapped = 0.95f, kFeatureExponent = 0.5f;

// FLIP's kernels folded (flip_convolve.h); `pad`: the largest radius, the
// row buffers' margin on each side and the vertical pass's row window.
struct Kernels {
  FoldedKernel y, cx, cz1, cz2, gauss, d1, d2;
  int pad = 0;
};

Kernels folded_kernels(float ppd) {
  const SpatialFilters s = spatial_filters(ppd);
  const FeatureFilters f = feature_filters(ppd);
  Kernels k{fold_kernel(s.y),     fold_kernel(s.cx), fold_kernel(s.cz1), fold_kernel(s.cz2),
            fold_kernel(f.gauss), fold_kernel(f.d1), fold_kernel(f.d2),  0};
  for (const FoldedKernel* c : {&k.y, &k.cx, &k.cz1, &k.cz2, &k.gauss, &k.d1, &k.d2}) k.pad = std::max(k.pad, c->radius);
  return k;
}

// A vertical strip of columns [x0, x0 + n), one job: walked top to bottom.
// 128 columns: the ring of both images (2 x 7 planes x 21 rows) is ~150 KB, and
// a strip narrower than the image skips more of a render's unchanged background.
struct Strip {
  int x0, n;
};
constexpr int kStripWidth = 128;

float clamp01(float v) { return std::min(std::max(v, 0.0f), 1.0f); }

// One row of an image in YCxCz (and the achromatic channel normalised to
// [0, 1] for the feature filters), with clamp-to-edge margins of `pad`.
struct PaddedRow {
  std::vector<float> y, cx, cz, yn;
  explicit PaddedRow(size_t n) : y(n), cx(n), cz(n), yn(n) {}
};

// The value LDR-FLIP sees: clamped, after HDR-FLIP's exposure and tone map if any.
float displayed(float v, const ToneMapStep& step) { return clamp01(step.enabled ? aces_tone_map(v * step.scale) : v); }

// The columns [x0 - pad, x0 + n + pad) of a row (clamped to the image) in YCxCz.
void load_row(const RgbView& im, int row, const Strip& s, int pad, const ToneMapStep& step, PaddedRow& out) {
  const int w = im.width;
  const float* pixels = im.data + size_t(row) * size_t(w) * im.stride;
  for (int i = 0; i < s.n + 2 * pad; ++i) {
    const float* p = pixels + size_t(std::min(std::max(s.x0 + i - pad, 0), w - 1)) * im.stride;
    const Colour c = xyz_to_ycxcz(linear_rgb_to_xyz({displayed(p[0], step), displayed(p[1], step), displayed(p[2], step)}));
    out.y[size_t(i)] = c.x;
    out.cx[size_t(i)] = c.y;
    out.cz[size_t(i)] = c.z;
    out.yn[size_t(i)] = (c.x + 16.0f) / 116.0f;
  }
}

// A strip's last `slots` = 2 pad + 1 horizontally filtered rows of one image:
// the four spatial channels (Y, Cx, blue-yellow's two factors) and the three
// feature responses (1st and 2nd x-derivative, Gaussian) of the normalised
// achromatic channel, each a plane of slots x n floats.
enum RingPlane { kRingY, kRingCx, kRingCz1, kRingCz2, kRingD1, kRingD2, kRingG, kRingPlanes };
struct RowRing {
  int slots = 0, n = 0;
  std::vector<float> data;
  RowRing(int slot_count, int width) : slots(slot_count), n(width), data(size_t(kRingPlanes) * slot_count * width) {}
  float* plane(int p) { return data.data() + size_t(p) * size_t(slots) * size_t(n); }
  const float* plane(int p) const { return data.data() + size_t(p) * size_t(slots) * size_t(n); }
  int slot(int virtual_row) const { return ((virtual_row % slots) + slots) % slots; }
};

// Filters image row clamp(virtual_row) of the strip horizontally into its slot.
void filter_row_horizontally(const RgbView& im, int virtual_row, const Strip& s, const Kernels& k,
                             const ToneMapStep& step, PaddedRow& scratch, RowRing& ring) {
  load_row(im, std::min(std::max(virtual_row, 0), im.height - 1), s, k.pad, step, scratch);
  const size_t at = size_t(ring.slot(virtual_row)) * size_t(s.n);
  convolve_row(scratch.y.data() + k.pad, k.y, ring.plane(kRingY) + at, s.n);
  convolve_row(scratch.cx.data() + k.pad, k.cx, ring.plane(kRingCx) + at, s.n);
  convolve_row(scratch.cz.data() + k.pad, k.cz1, ring.plane(kRingCz1) + at, s.n);
  convolve_row(scratch.cz.data() + k.pad, k.cz2, ring.plane(kRingCz2) + at, s.n);
  convolve_row(scratch.yn.data() + k.pad, k.d1, ring.plane(kRingD1) + at, s.n);
  convolve_row(scratch.yn.data() + k.pad, k.d2, ring.plane(kRingD2) + at, s.n);
  convolve_row(scratch.yn.data() + k.pad, k.gauss, ring.plane(kRingG) + at, s.n);
}

// One row of one image filtered in both directions: spatially filtered YCxCz,
// edge and point responses' magnitudes.
struct FilteredRow {
  std::vector<float> y, cx, cz1, cz2, dx, ddx, dy, ddy;
  explicit FilteredRow(size_t n) : y(n), cx(n), cz1(n), cz2(n), dx(n), ddx(n), dy(n), ddy(n) {}
};

// `offset` (centre-indexed, |j| <= pad): where the ring holds row + j in a plane.
void filter_row_vertically(const RowRing& h, const Kernels& k, const std::ptrdiff_t* offset, FilteredRow& f) {
  const int n = h.n;
  convolve_column(h.plane(kRingY), offset, k.y, f.y.data(), n);
  convolve_column(h.plane(kRingCx), offset, k.cx, f.cx.data(), n);
  convolve_column(h.plane(kRingCz1), offset, k.cz1, f.cz1.data(), n);
  convolve_column(h.plane(kRingCz2), offset, k.cz2, f.cz2.data(), n);
  convolve_column(h.plane(kRingD1), offset, k.gauss, f.dx.data(), n);
  convolve_column(h.plane(kRingD2), offset, k.gauss, f.ddx.data(), n);
  convolve_column(h.plane(kRingG), offset, k.d1, f.dy.data(), n);
  convolve_column(h.plane(kRingG), offset, k.d2, f.ddy.data(), n);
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
float colour_error(float distance, const ColourScale& s) {
  const float d = std::pow(distance, kColourExponent);
  if (d < s.pccmax) return d * kColourCutMapped / s.pccmax;
  return kColourCutMapped + (d - s.pccmax) / (s.cmax - s.pccmax) * (1.0f - kColourCutMapped);
}

float feature_error(const FilteredRow& r, const FilteredRow& t, int x) {
  const float edge_r = std::sqrt(r.dx[x] * r.dx[x] + r.dy[x] * r.dy[x]);
  const float edge_t = std::sqrt(t.dx[x] * t.dx[x] + t.dy[x] * t.dy[x]);
  const float point_r = std::sqrt(r.ddx[x] * r.ddx[x] + r.ddy[x] * r.ddy[x]);
  const float point_t = std::sqrt(t.ddx[x] * t.ddx[x] + t.ddy[x] * t.ddy[x]);
  const float largest = std::max(std::fabs(edge_r - edge_t), std::fabs(point_r - point_t));
  static_assert(kFeatureExponent == 0.5f, "the square root below is q_f's power");
  return std::sqrt(largest / std::sqrt(2.0f));
}

// Per pixel of a filtered row pair: the HyAB distance of the perceived colours
// and the feature error. No powers or calls: the loop vectorises (built for
// AVX2 too, as the convolutions; no FMA, the same rounding).
VKPHONG_FLIP_VECTOR_CLONES void row_distances(const FilteredRow& r, const FilteredRow& t, float* distance,
                                              float* feature) {
  const int n = int(r.y.size());
  for (int x = 0; x < n; ++x) {
    distance[x] = hyab(perceived(r, x), perceived(t, x));
    feature[x] = feature_error(r, t, x);
  }
}

void check_pair(const RgbView& reference, const RgbView& test, float ppd) {
  if (!(ppd > 0) || !std::isfinite(ppd)) fail(ErrorKind::Usage, "FLIP: pixels per degree must be a number > 0");
  for (const RgbView* im : {&reference, &test})
    if (im->width <= 0 || im->height <= 0 || im->data == nullptr || im->stride < 3)
      fail(ErrorKind::Input, "FLIP: an image is empty or malformed");
  if (reference.stride != test.stride) fail(ErrorKind::Input, "FLIP: the images' pixels are laid out differently");
  if (reference.width != test.width || reference.height != test.height)
    fail(ErrorKind::Input, "FLIP: different sizes: " + std::to_string(reference.width) + "x" +
                               std::to_string(reference.height) + " vs " + std::to_string(test.width) + "x" +
                               std::to_string(test.height));
}

// Where the pair is bitwise the same over an output row's whole footprint,
// every filtered value of both is too and the row's error is exactly 0: such
// rows (a render's background, unchanged regions) are skipped, and so are the
// horizontal rows only they read. Per strip, as indices of rows.
struct StripSkips {
  std::vector<char> output;      // by row
  std::vector<char> horizontal;  // by virtual row + pad (rows -pad .. h - 1 + pad, clamped)
};

// With a stride over 3 the samples between pixels (alpha) are compared too:
// a row is then skipped less often, never wrongly.
StripSkips strip_skips(const RgbView& r, const RgbView& t, const Strip& s, int pad) {
  const int w = r.width, h = r.height;
  const size_t first = size_t(std::max(0, s.x0 - pad)) * r.stride;
  const size_t count = size_t(std::min(w, s.x0 + s.n + pad)) * r.stride - first;
  std::vector<int> differing_before(size_t(h + 2 * pad) + 1, 0);  // over virtual rows
  for (int v = -pad; v < h + pad; ++v) {
    const size_t at = size_t(std::min(std::max(v, 0), h - 1)) * size_t(w) * r.stride + first;
    const bool same = std::memcmp(r.data + at, t.data + at, count * sizeof(float)) == 0;
    differing_before[size_t(v + pad) + 1] = differing_before[size_t(v + pad)] + (same ? 0 : 1);
  }
  StripSkips k;
  std::vector<int> computed_before(size_t(h) + 1, 0);
  for (int row = 0; row < h; ++row) {
    // The row reads virtual rows row - pad .. row + pad: indices row .. row + 2 pad.
    k.output.push_back(differing_before[size_t(row + 2 * pad) + 1] == differing_before[size_t(row)]);
    computed_before[size_t(row) + 1] = computed_before[size_t(row)] + (k.output.back() ? 0 : 1);
  }
  for (int v = -pad; v < h + pad; ++v) {
    const int lo = std::max(0, v - pad), hi = std::min(h - 1, v + pad);
    k.horizontal.push_back(lo > hi || computed_before[size_t(hi) + 1] == computed_before[size_t(lo)]);
  }
  return k;
}

// The strip's rows top to bottom: each step filters the row `pad` below into
// the rings (the first 2 pad rows before), then the row vertically, and
// max's its error into `worst`.
void filter_strip(const RgbView& reference, const RgbView& test, const Strip& s, const Kernels& k,
                  const ToneMapStep& step, const ColourScale& scale, std::vector<float>& worst) {
  const int slots = 2 * k.pad + 1, w = reference.width, h = reference.height;
  RowRing ring_r(slots, s.n), ring_t(slots, s.n);
  PaddedRow scratch(size_t(s.n + 2 * k.pad));
  FilteredRow fr{size_t(s.n)}, ft{size_t(s.n)};
  std::vector<float> distance(size_t(s.n)), feature(size_t(s.n));
  std::vector<std::ptrdiff_t> offsets(static_cast<size_t>(slots));
  const StripSkips skip = strip_skips(reference, test, s, k.pad);
  const auto filter_ahead = [&](int virtual_row) {
    if (skip.horizontal[size_t(virtual_row + k.pad)]) return;
    filter_row_horizontally(reference, virtual_row, s, k, step, scratch, ring_r);
    filter_row_horizontally(test, virtual_row, s, k, step, scratch, ring_t);
  };
  for (int v = -k.pad; v < k.pad; ++v) filter_ahead(v);
  for (int row = 0; row < h; ++row) {
    filter_ahead(row + k.pad);
    if (skip.output[size_t(row)]) continue;
    for (int j = -k.pad; j <= k.pad; ++j) offsets[size_t(j + k.pad)] = std::ptrdiff_t(ring_r.slot(row + j)) * s.n;
    filter_row_vertically(ring_r, k, offsets.data() + k.pad, fr);
    filter_row_vertically(ring_t, k, offsets.data() + k.pad, ft);
    row_distances(fr, ft, distance.data(), feature.data());
    float* out = &worst[size_t(row) * size_t(w) + size_t(s.x0)];
    for (int x = 0; x < s.n; ++x)
      out[x] = std::max(out[x], std::pow(colour_error(distance[size_t(x)], scale), 1.0f - feature[size_t(x)]));
  }
}

}  // namespace

void ldr_flip_max_into(const RgbView& reference, const RgbView& test, float ppd, const ToneMapStep& step,
                       std::vector<float>& worst) {
  check_pair(reference, test, ppd);
  const Kernels k = folded_kernels(ppd);
  const int w = reference.width, h = reference.height;
  const size_t n = size_t(w) * size_t(h);
  if (worst.size() != n) fail(ErrorKind::Input, "FLIP: error map of the wrong size");
  const float cmax = max_colour_distance(kColourExponent);
  const ColourScale scale{cmax, kColourCut * cmax};
  const int strips = (w + kStripWidth - 1) / kStripWidth;
  parallel_for(size_t(strips), [&](size_t i) {
    const Strip s{int(i) * kStripWidth, std::min(kStripWidth, w - int(i) * kStripWidth)};
    filter_strip(reference, test, s, k, step, scale, worst);
  });
}

RgbView view_of(const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != size_t(image.width) * size_t(image.height) * 3)
    fail(ErrorKind::Input, "FLIP: an image is empty or malformed");
  return {image.width, image.height, image.rgb.data(), 3};
}

std::vector<float> ldr_flip(const RgbView& reference, const RgbView& test, float ppd) {
  std::vector<float> error =
      huge_page_vector<float>(size_t(std::max(0, reference.width)) * size_t(std::max(0, reference.height)), 0.0f);
  ldr_flip_max_into(reference, test, ppd, ToneMapStep{}, error);
  return error;
}

std::vector<float> ldr_flip(const RgbImage& reference, const RgbImage& test, float ppd) {
  return ldr_flip(view_of(reference), view_of(test), ppd);
}

}  // namespace vkphong::flip
