// FLIP's separable convolutions with each kernel folded about its centre:
// every kernel FLIP uses is symmetric (the Gaussians, the 2nd derivative) or
// antisymmetric (the 1st derivative), so a pair of taps costs one multiply,
// not two. The loops run over contiguous floats and vectorise.
#pragma once

#include <cstddef>
#include <vector>

// FLIP's inner loops (these convolutions, most of its time, and the per-pixel
// colour distances) vectorise: built twice on x86-64 GCC, for AVX2 (8 floats
// a step) and the baseline SSE2 (4), picked at load time by the CPU (no FMA:
// the same rounding as SSE2).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define VKPHONG_FLIP_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VKPHONG_FLIP_VECTOR_CLONES
#endif

namespace vkphong::flip {

// The right half w(0) .. w(radius) of a kernel with w(-j) = w(j), or with
// w(-j) = -w(j) and w(0) = 0 when `odd`. Tail taps whose weight is below
// 1e-7 of the largest are dropped (under float's resolution of the sum: the
// narrow achromatic and red-green Gaussians share the blue-yellow one's
// radius in FLIP, but their outer taps are ~1e-12).
struct FoldedKernel {
  int radius = 0;
  bool odd = false;
  std::vector<float> half;
};

// `taps` has 2 r + 1 weights, centre at r; it must be symmetric or
// antisymmetric (FLIP's are, to the last bit or two of the lobes' normalisation).
FoldedKernel fold_kernel(const std::vector<float>& taps);

// dst[x] = sum_j w(j) centre[x + j] for x in [0, n); centre[-radius] and
// centre[n - 1 + radius] must be readable (the row's clamped margins).
void convolve_row(const float* centre, const FoldedKernel& k, float* dst, int n);

// dst[i] = sum_j w(j) plane[offset(j) + i] for i in [0, n), where offset(j) is
// centre_offset[j] (valid for |j| <= radius: the caller clamps rows at the edges).
void convolve_column(const float* plane, const std::ptrdiff_t* centre_offset, const FoldedKernel& k, float* dst,
                     int n);

}  // namespace vkphong::flip
