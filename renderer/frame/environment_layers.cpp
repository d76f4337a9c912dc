#include "frame/environment_layers.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>


namespace vkphong {

namespace {

// The channel of `image` named `layer`.`c`; a missing one is a program error.
int aov_channel(const Image& image, const std::string& layer, char c) {
  const int i = image.channel_index(layer + "." + c);
  if (i < 0) throw std::logic_error("environment layers: the frame has no " + layer + " layer");
  return i;
}

}  // namespace

void merge_environment_layers(Image& frame, const Image& environment_frame) {
  if (frame.width != environment_frame.width || frame.height != environment_frame.height)
    throw std::logic_error("environment layers: the two frames differ in size");
  const char* const rgb = "RGB";
  struct Term {
    const char* part_of;  // the layer of the first frame that holds it too
    const char* name;     // its own layer
  };
  const Term terms[] = {{"ambient", "environment_diffuse"}, {"specular", "environment_specular"}};
  const size_t old_stride = frame.channels.size(), env_stride = environment_frame.channels.size();
  std::vector<int> whole, part;  // per new channel: the first frame's layer, the second's
  for (const Term& t : terms)
    for (int c = 0; c < 3; ++c) {
      whole.push_back(aov_channel(frame, t.part_of, rgb[c]));
      part.push_back(aov_channel(environment_frame, t.part_of, rgb[c]));
      frame.channels.push_back(std::string(t.name) + "." + rgb[c]);
    }
  const size_t stride = frame.channels.size(), pixels = size_t(frame.width) * size_t(frame.height);
  std::vector<float> merged(pixels * stride);
  for (size_t p = 0; p < pixels; ++p) {
    float* out = &merged[p * stride];
    const float* in = &frame.pixels[p * old_stride];
    const float* env = &environment_frame.pixels[p * env_stride];
    std::copy(in, in + old_stride, out);
    for (size_t k = 0; k < whole.size(); ++k) {
      // At most the whole: fast-phong clamps each term's quadratic at 0
      // (fast_phong.frag), so the highlight's part plus the environment's can
      // clamp where the environment's alone does not; elsewhere rounding.
      const float term = std::min(env[part[k]], in[whole[k]]);
      out[old_stride + k] = term;
      out[whole[k]] = in[whole[k]] - term;
    }
  }
  frame.pixels = std::move(merged);
}

}  // namespace vkphong
