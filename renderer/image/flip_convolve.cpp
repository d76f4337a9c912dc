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

// The first tap (pair) assigns, the rest accumulate: no zero fill, a pass
// less over dst.
VKPHONG_FLIP_VECTOR_CLONES void convolve_row(const float* c, const FoldedKernel& k, float* dst, int n) {
  const float* w = k.half.data();
  if (k.odd) {
    for (int x = 0; x < n; ++x) dst[x] = w[1] * (c[x + 1] - c[x - 1]);
    for (int j = 2; j <= k.radius; ++j) {
      const float wj = w[j];
      for (int x = 0; x < n; ++x) dst[x] += wj * (c[x + j] - c[x - j]);
    }
    return;
  }
  for (int x = 0; x < n; ++x) dst[x] = w[0] * c[x];
  for (int j = 1; j <= k.radius; ++j) {
    const float wj = w[j];
    for (int x = 0; x < n; ++x) dst[x] += wj * (c[x + j] + c[x - j]);
  }
}

VKPHONG_FLIP_VECTOR_CLONES void convolve_column(const float* plane, const std::ptrdiff_t* offset, const FoldedKernel& k, float* dst, int n) {
  const float* w = k.half.data();
  if (k.odd) {
    const float *p = plane + offset[1], *m = plane + offset[-1];
    for (int i = 0; i < n; ++i) dst[i] = w[1] * (p[i] - m[i]);
    for (int j = 2; j <= k.radius; ++j) {
      const float wj = w[j];
      const float *pj = plane + offset[j], *mj = plane + offset[-j];
      for (int i = 0; i < n; ++i) dst[i] += wj * (pj[i] - mj[i]);
    }
    return;
  }
  const float* c = plane + offset[0];
  for (int i = 0; i < n; ++i) dst[i] = w[0] * c[i];
  for (int j = 1; j <= k.radius; ++j) {
    const float wj = w[j];
    const float *pj = plane + offset[j], *mj = plane + offset[-j];
    for (int i = 0; i < n; ++i) dst[i] += wj * (pj[i] + mj[i]);
  }
}

}  // namespace vkphong::flip
