#include "image/flip_convolve.h"

#include <algorithm>
#include <cmath>

namespace vkphong::flip {

FoldedKernel fold_kernel(const std::vector<float>& taps) {
  FoldedKernel k;
  const int r = int(taps.size() / 2);
  // FLIP's one antisymmetric kernel (the 1st derivative) is the one with a zero centre.
  k.odd = r > 0 && taps[size_t(r)] == 0.0f;
  float largest = 0;
  for (float w : taps) largest = std::max(largest, std::fabs(w));
  k.radius = r;
  while (k.radius > 1 && std::fabs(taps[size_t(r + k.radius)]) < 1e-7f * largest) --k.radius;
  for (int j = 0; j <= k.radius; ++j) k.half.push_back(taps[size_t(r + j)]);
  return k;
}

namespace {

// Outputs are made kConvolveChunk at a time, their sums held in registers
// over all the taps and stored once: a tap costs two loads, not the three
// loads and a store of a pass over dst per tap (measured: HDR-FLIP of a 1080p
// render pair 0.59 -> 0.25 s of CPU with the in-place input of flip.h's
// RgbView). Per output the taps are summed in the same order as one pass per
// tap would: the same floats. Inlined (always): a call would run the baseline
// build inside the AVX2 clone.
constexpr int kConvolveChunk = 16;

// One output: the folded sum, the first tap (pair) assigned, as the chunks do.
// plus(j) / minus(j): the inputs at +j and -j.
template <typename Plus, typename Minus>
[[gnu::always_inline]] inline float folded_sum(const FoldedKernel& k, const Plus& plus, const Minus& minus) {
  const float* w = k.half.data();
  if (k.odd) {
    float s = w[1] * (plus(1) - minus(1));
    for (int j = 2; j <= k.radius; ++j) s += w[j] * (plus(j) - minus(j));
    return s;
  }
  float s = w[0] * plus(0);
  for (int j = 1; j <= k.radius; ++j) s += w[j] * (plus(j) + minus(j));
  return s;
}

// kConvolveChunk outputs at once: p(j) and m(j) point at the chunk's inputs at +j and -j.
template <typename Plus, typename Minus>
[[gnu::always_inline]] inline void folded_chunk(const FoldedKernel& k, const Plus& p, const Minus& m, float* dst) {
  const float* w = k.half.data();
  float acc[kConvolveChunk];
  if (k.odd) {
    const float *p1 = p(1), *m1 = m(1);
    for (int l = 0; l < kConvolveChunk; ++l) acc[l] = w[1] * (p1[l] - m1[l]);
    for (int j = 2; j <= k.radius; ++j) {
      const float *pj = p(j), *mj = m(j);
      for (int l = 0; l < kConvolveChunk; ++l) acc[l] += w[j] * (pj[l] - mj[l]);
    }
  } else {
    const float* c = p(0);
    for (int l = 0; l < kConvolveChunk; ++l) acc[l] = w[0] * c[l];
    for (int j = 1; j <= k.radius; ++j) {
      const float *pj = p(j), *mj = m(j);
      for (int l = 0; l < kConvolveChunk; ++l) acc[l] += w[j] * (pj[l] + mj[l]);
    }
  }
  for (int l = 0; l < kConvolveChunk; ++l) dst[l] = acc[l];
}

}  // namespace

VKPHONG_FLIP_VECTOR_CLONES void convolve_row(const float* c, const FoldedKernel& k, float* dst, int n) {
  int x = 0;
  for (; x + kConvolveChunk <= n; x += kConvolveChunk) {
    const float* at = c + x;
    folded_chunk(k, [at](int j) { return at + j; }, [at](int j) { return at - j; }, dst + x);
  }
  for (; x < n; ++x) {
    const float* at = c + x;
    dst[x] = folded_sum(k, [at](int j) { return at[j]; }, [at](int j) { return at[-j]; });
  }
}

VKPHONG_FLIP_VECTOR_CLONES void convolve_column(const float* plane, const std::ptrdiff_t* offset, const FoldedKernel& k,
                                                float* dst, int n) {
  int i = 0;
  for (; i + kConvolveChunk <= n; i += kConvolveChunk) {
    const float* at = plane + i;
    folded_chunk(k, [at, offset](int j) { return at + offset[j]; }, [at, offset](int j) { return at + offset[-j]; },
                 dst + i);
  }
  for (; i < n; ++i) {
    const float* at = plane + i;
    dst[i] = folded_sum(k, [at, offset](int j) { return at[offset[j]]; }, [at, offset](int j) { return at[offset[-j]]; });
  }
}

}  // namespace vkphong::flip
