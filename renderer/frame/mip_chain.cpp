#include "frame/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace vkphong {
namespace {

// The sRGB transfer function and its inverse (IEC 61966-2-1), in double.
double srgb_decode(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

struct SrgbTables {
  std::array<float, 256> linear;  // code -> linear value
  // midpoint[k]: the linear value where the encoded value crosses k + 1/2,
  // so a linear v encodes to the number of midpoints below or at it.
  std::array<float, 255> midpoint;
  // guess[i]: the code of v = i / kSteps, a start for the midpoint walk. kSteps
  // is a power of two (v * kSteps is exact) and fine enough that a step holds
  // at most one midpoint (the closest two, at the dark end, are 1 / (12.92 *
  // 255) = 3.0e-4 apart; a step is 2.4e-4), so the walk takes one step at most.
  static constexpr int kSteps = 4096;
  std::array<uint8_t, kSteps + 1> guess;
  SrgbTables() {
    for (int c = 0; c < 256; ++c) linear[size_t(c)] = float(srgb_decode(c / 255.0));
    for (int k = 0; k < 255; ++k) midpoint[size_t(k)] = float(srgb_decode((k + 0.5) / 255.0));
    int code = 0;
    for (int i = 0; i <= kSteps; ++i) {
      while (code < 255 && float(i) / float(kSteps) >= midpoint[size_t(code)]) ++code;
      guess[size_t(i)] = uint8_t(code);
    }
  }
  // The nearest 8-bit sRGB code (in sRGB space, as an encoder rounds).
  uint8_t encode(float v) const {
    v = std::clamp(v, 0.0f, 1.0f);
    int code = guess[size_t(v * float(kSteps))];  // at or below the answer: guess is monotonic and exact at i / kSteps
    code += code < 255 && v >= midpoint[size_t(code)];  // the one step (without a branch to mispredict)
    while (code < 255 && v >= midpoint[size_t(code)]) ++code;  // never taken (see kSteps); kept exact regardless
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

// One level, built row by row as the rows of the level above arrive (in
// order, as floats): each source row is filtered along x and added, with its
// weight along y, to the one or two output rows it covers; an output row is
// complete at its last source row. So a chain needs O(width) floats per
// level besides its bytes -- never a float copy of a level (an 8k texture's
// level 1 in float would be 1 GB).
class LevelBuilder {
 public:
  LevelBuilder(int w, int h, const MipLevelView& out)
      : tx_(box_taps(w, out.width)), ty_(box_taps(h, out.height)), out_(out),
        acc_{std::vector<float>(size_t(out.width) * 4, 0.0f), std::vector<float>(size_t(out.width) * 4, 0.0f)},
        filtered_(size_t(out.width) * 4) {}

  // Source row y; calls emit(row, floats) for each output row it completes.
  template <class Emit>
  void add_row(int y, const float* src, const Emit& emit) {
    const int nw = out_.width;
    for (int x = 0; x < nw; ++x) {
      const Taps& u = tx_[size_t(x)];
      const float* s = src + size_t(u.first) * 4;
      float* f = &filtered_[size_t(x) * 4];
      for (int c = 0; c < 4; ++c) {
        float v = u.weights[0] * s[c];
        for (int t = 1; t < u.count; ++t) v += u.weights[t] * s[4 * t + c];
        f[c] = v;
      }
    }
    // The output rows holding y: next_ and, when their taps overlap, next_ + 1.
    for (int row = next_; row < out_.height && ty_[size_t(row)].first <= y; ++row) {
      const Taps& v = ty_[size_t(row)];
      if (y >= v.first + v.count) continue;
      std::vector<float>& acc = acc_[row % 2];
      const float wy = v.weights[y - v.first];
      for (size_t i = 0; i < acc.size(); ++i) acc[i] += wy * filtered_[i];
      if (y == v.first + v.count - 1) {  // complete
        emit(row, acc.data());
        std::fill(acc.begin(), acc.end(), 0.0f);
        next_ = row + 1;
      }
    }
  }

 private:
  std::vector<Taps> tx_, ty_;
  MipLevelView out_;
  std::vector<float> acc_[2];  // output rows next_ and next_ + 1
  std::vector<float> filtered_;
  int next_ = 0;               // the first output row not yet complete
};

}  // namespace

uint32_t full_mip_levels(int width, int height) {
  uint32_t levels = 1;
  while ((std::max(width, height) >> levels) > 0) ++levels;
  return levels;
}

std::vector<MipLevel> mip_chain(int width, int height, const std::vector<uint8_t>& rgba, bool srgb) {
  std::vector<MipLevel> levels(full_mip_levels(width, height) - 1);
  std::vector<MipLevelView> views;
  int w = width, h = height;
  for (MipLevel& m : levels) {
    m.width = w = std::max(1, w / 2);
    m.height = h = std::max(1, h / 2);
    m.rgba.resize(size_t(m.width) * size_t(m.height) * 4);
    views.push_back({m.width, m.height, m.rgba.data(), size_t(m.width) * 4});
  }
  mip_chain_into(width, height, rgba.data(), srgb, views);
  return levels;
}

void mip_chain_into(int width, int height, const uint8_t* rgba, bool srgb, const std::vector<MipLevelView>& levels,
                    const std::vector<int>& stored, size_t rgba_pitch) {
  const SrgbTables& tables = srgb_tables();
  std::array<float, 256> unorm;
  for (int c = 0; c < 256; ++c) unorm[size_t(c)] = c / 255.0f;
  const std::array<float, 256>& colour = srgb ? tables.linear : unorm;  // alpha is always linear
  auto encode_unorm = [](float v) { return uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };

  if (levels.empty()) return;
  std::vector<LevelBuilder> builders;
  builders.reserve(levels.size());
  int w = width, h = height;
  for (const MipLevelView& m : levels) {
    builders.emplace_back(w, h, m);
    w = m.width;
    h = m.height;
  }
  const bool all_four = stored == std::vector<int>{0, 1, 2, 3};
  // A completed row of level k + 1 (index k): stored as bytes, passed on to the next level as floats.
  std::function<void(size_t, int, const float*)> emit = [&](size_t k, int row, const float* v) {
    const MipLevelView& m = levels[k];
    uint8_t* out = m.data + size_t(row) * m.row_pitch;
    auto encode = [&](int i, int c) { return c < 3 && srgb ? tables.encode(v[i + c]) : encode_unorm(v[i + c]); };
    if (all_four) {
      for (int i = 0; i < m.width * 4; i += 4)
        for (int c = 0; c < 4; ++c) out[i + c] = encode(i, c);
    } else {
      uint8_t* o = out;
      for (int i = 0; i < m.width * 4; i += 4)
        for (int c : stored) *o++ = encode(i, c);
    }
    if (k + 1 < levels.size())
      builders[k + 1].add_row(row, v, [&](int r, const float* next) { emit(k + 1, r, next); });
  };
  std::vector<float> src(size_t(width) * 4);
  for (int y = 0; y < height; ++y) {
    const uint8_t* s = rgba + size_t(y) * (rgba_pitch ? rgba_pitch : size_t(width) * 4);
    for (int i = 0; i < width * 4; i += 4) {
      src[size_t(i)] = colour[s[i]];
      src[size_t(i) + 1] = colour[s[i + 1]];
      src[size_t(i) + 2] = colour[s[i + 2]];
      src[size_t(i) + 3] = unorm[s[i + 3]];
    }
    builders[0].add_row(y, src.data(), [&](int r, const float* v) { emit(0, r, v); });
  }
}

}  // namespace vkphong
