#include "image/luminance.h"

#include "util/error.h"

namespace vkphong {

Image to_luminance(const Image& in) {
  const int r = in.channel_index("R"), g = in.channel_index("G"), b = in.channel_index("B");
  if (r < 0 || g < 0 || b < 0) fail(ErrorKind::Input, "a grey-level image needs R, G and B");
  const int a = in.channel_index("A");
  Image out;
  out.width = in.width;
  out.height = in.height;
  out.channels = {"Y"};
  std::vector<int> kept;
  for (int c = 0; c < int(in.channels.size()); ++c)
    if (c != r && c != g && c != b && c != a) {
      out.channels.push_back(in.channels[size_t(c)]);
      kept.push_back(c);
    }
  const size_t n = size_t(in.width) * in.height, nin = in.channels.size(), nout = out.channels.size();
  out.pixels.resize(n * nout);
  for (size_t i = 0; i < n; ++i) {
    const float* p = &in.pixels[i * nin];
    float* q = &out.pixels[i * nout];
    q[0] = float(kLumaR * p[r] + kLumaG * p[g] + kLumaB * p[b]);
    for (size_t k = 0; k < kept.size(); ++k) q[1 + k] = p[kept[k]];
  }
  return out;
}

}  // namespace vkphong
