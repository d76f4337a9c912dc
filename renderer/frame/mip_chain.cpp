#include "frame/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vkphong {
namespace {

// The sRGB transfer function and its inverse (IEC 61966-2-1), in double.
double srgb_decode(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

struct SrgbTables {
  std::array<float, 256> linear;  // code -> linear value
  // midpoint[k]: the linear value where the encoded value crosses k + 1/2,
  // so a linear v encodes to the number of midpoints below or at it.
  std::array<float, 255> midpoint;
  std::array<uint8_t, 1025> guess;  // the code of v = i / 1024: a start for the midpoint walk
  SrgbTables() {
    for (int c = 0; c < 256; ++c) linear[size_t(c)] = float(srgb_decode(c / 255.0));
    for (int k = 0; k < 255; ++k) midpoint[size_t(k)] = float(srgb_decode((k + 0.5) / 255.0));
    int code = 0;
    for (int i = 0; i <= 1024; ++i) {
      while (code < 255 && i / 1024.0f >= midpoint[size_t(code)]) ++code;
      guess[size_t(i)] = uint8_t(code);
    }
  }
  // The nearest 8-bit sRGB code (in sRGB space, as an encoder rounds).
  uint8_t encode(float v) const {
    v = std::clamp(v, 0.0f, 1.0f);
    int code = guess[size_t(v * 1024.0f)];  // at or below the answer: guess is monotonic and exact at i / 1024
    while (code < 255 && v >= midpoint[size_t(code)]) ++code;
    return uint8_t(code);
  }
};

const SrgbTables& srgb_tables() {
  static const SrgbTables tables;
  return tables;
}

// The box filter from n texels to m = max(1, n / 2) along one axis: output i
// covers source [i n/m, (i + 1) n/m), each source texel weighted by its
// overlap. That interval is 2 texels long (n even), 2 + 1/m (n odd; it never
// spans more than 3 texels) or 1 (n = 1).
struct Taps {
  int first = 0, count = 0;
  float weights[3] = {0, 0, 0};
};

std::vector<Taps> box_taps(int n, int m) {
  std::vector<Taps> taps(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    const double a = double(i) * n / m, b = double(i + 1) * n / m;
    Taps& t = taps[size_t(i)];
    t.first = int(std::floor(a));
    for (int j = t.first; j < int(std::ceil(b)); ++j)
      t.weights[t.count++] = float((std::min(b, j + 1.0) - std::max(a, double(j))) / (b - a));
  }
  return taps;
}

// One level from the one before (w x h; `row(y, out)` writes source row y as
// 4 w floats): each contributing source row filtered along x, summed along y.
template <class RowFn>
std::vector<float> downsample(int w, int h, int nw, int nh, const RowFn& row) {
  const std::vector<Taps> tx = box_taps(w, nw), ty = box_taps(h, nh);
  std::vector<float> out(size_t(nw) * size_t(nh) * 4, 0.0f), src(size_t(w) * 4);
  for (int y = 0; y < nh; ++y) {
    float* o = &out[size_t(y) * size_t(nw) * 4];
    const Taps& v = ty[size_t(y)];
    for (int k = 0; k < v.count; ++k) {
      row(v.first + k, src.data());
      const float wy = v.weights[k];
      for (int x = 0; x < nw; ++x) {
        const Taps& u = tx[size_t(x)];
        const float* s = &src[size_t(u.first) * 4];
        for (int c = 0; c < 4; ++c) {
          float acc = u.weights[0] * s[c];
          for (int t = 1; t < u.count; ++t) acc += u.weights[t] * s[4 * t + c];
          o[x * 4 + c] += wy * acc;
        }
      }
    }
  }
  return out;
}

}  // namespace

uint32_t full_mip_levels(int width, int height) {
  uint32_t levels = 1;
  while ((std::max(width, height) >> levels) > 0) ++levels;
  return levels;
}

std::vector<MipLevel> mip_chain(int width, int height, const std::vector<uint8_t>& rgba, bool srgb) {
  const SrgbTables& tables = srgb_tables();
  std::array<float, 256> unorm;
  for (int c = 0; c < 256; ++c) unorm[size_t(c)] = c / 255.0f;
  const std::array<float, 256>& colour = srgb ? tables.linear : unorm;  // alpha is always linear
  auto encode_unorm = [](float v) { return uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  std::vector<MipLevel> levels;
  std::vector<float> prev;  // the previous level in float (level 0 is decoded row by row)
  int w = width, h = height;
  for (uint32_t level = 1; level < full_mip_levels(width, height); ++level) {
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    std::vector<float> next;
    if (level == 1) {
      next = downsample(w, h, nw, nh, [&](int y, float* out) {
        const uint8_t* s = &rgba[size_t(y) * size_t(w) * 4];
        for (int i = 0; i < w * 4; i += 4) {
          out[i] = colour[s[i]];
          out[i + 1] = colour[s[i + 1]];
          out[i + 2] = colour[s[i + 2]];
          out[i + 3] = unorm[s[i + 3]];
        }
      });
    } else {
      next = downsample(w, h, nw, nh, [&](int y, float* out) {
        std::copy_n(&prev[size_t(y) * size_t(w) * 4], size_t(w) * 4, out);
      });
    }
    MipLevel m{nw, nh, std::vector<uint8_t>(next.size())};
    for (size_t i = 0; i < next.size(); i += 4) {
      for (size_t c = 0; c < 3; ++c) m.rgba[i + c] = srgb ? tables.encode(next[i + c]) : encode_unorm(next[i + c]);
      m.rgba[i + 3] = encode_unorm(next[i + 3]);
    }
    levels.push_back(std::move(m));
    prev = std::move(next);
    w = nw;
    h = nh;
  }
  return levels;
}

}  // namespace vkphong
