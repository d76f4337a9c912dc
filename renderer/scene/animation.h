// glTF 2.0 animation data, independent of tinygltf: keyframe samplers and the
// channels that drive node properties, and their sampling at a time t
// (glTF 2.0, "Animations" and Appendix C "Interpolation"). Times are seconds;
// before the first key a sampler holds the first key's value, after the last
// the last one's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vkphong {

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimatedPath { Translation, Rotation, Scale, Weights };
const char* to_string(Interpolation i);
const char* to_string(AnimatedPath p);
// Seconds for messages: "0.5", "1.25" (%g).
std::string format_seconds(double t);

// Keys and their values. `width` numbers per value (3: translation, scale; 4:
// a rotation quaternion x, y, z, w; the morph target count: weights).
// CUBICSPLINE stores three values per key: in-tangent, value, out-tangent.
struct AnimationSampler {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> times;   // strictly increasing, finite
  std::vector<double> values;  // times.size() * width (* 3 for CUBICSPLINE)
  size_t width = 0;
};

// Why `s` cannot be sampled ("" when it can): times not strictly increasing
// or not finite, a value count that does not match, non-finite values.
std::string sampler_problem(const AnimationSampler& s);

// The sampler's value at `t` (width numbers). `rotation`: LINEAR slerps along
// the shorter arc, and every interpolated quaternion is normalised. `s` must
// have no sampler_problem().
std::vector<double> sample(const AnimationSampler& s, double t, bool rotation);

struct AnimationChannel {
  int sampler = 0;   // into Animation::samplers
  int node = 0;      // the target node
  AnimatedPath path = AnimatedPath::Translation;
};

struct Animation {
  std::string name;  // the file's, else "animations[i]"
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;  // only usable ones (the loader warns about the rest)
  double start() const;  // the earliest key of its channels' samplers (0 without channels)
  double end() const;    // the latest
};

}  // namespace vkphong
