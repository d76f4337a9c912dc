#include "scene/gltf_animations.h"

#include <algorithm>
#include <optional>

#include "scene/gltf_accessors.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {
namespace {

std::optional<AnimatedPath> parse_path(const std::string& p) {
  if (p == "translation") return AnimatedPath::Translation;
  if (p == "rotation") return AnimatedPath::Rotation;
  if (p == "scale") return AnimatedPath::Scale;
  if (p == "weights") return AnimatedPath::Weights;
  return std::nullopt;
}

std::optional<Interpolation> parse_interpolation(const std::string& i) {
  if (i.empty() || i == "LINEAR") return Interpolation::Linear;
  if (i == "STEP") return Interpolation::Step;
  if (i == "CUBICSPLINE") return Interpolation::CubicSpline;
  return std::nullopt;
}

// The numbers per value a path's output accessor holds.
int components_of(AnimatedPath p) {
  switch (p) {
    case AnimatedPath::Translation:
    case AnimatedPath::Scale: return 3;
    case AnimatedPath::Rotation: return 4;
    case AnimatedPath::Weights: return 1;
  }
  return 0;
}

// samplers[index] read for `path` on `node`; throws Error with what is wrong.
AnimationSampler read_sampler(const tinygltf::Model& model, const tinygltf::Animation& anim, int index,
                              AnimatedPath path, int node) {
  if (index < 0 || size_t(index) >= anim.samplers.size())
    fail(ErrorKind::Input, "its sampler " + std::to_string(index) + " does not exist");
  const tinygltf::AnimationSampler& src = anim.samplers[size_t(index)];
  const std::string at = "samplers[" + std::to_string(index) + "]";
  AnimationSampler s;
  auto interpolation = parse_interpolation(src.interpolation);
  if (!interpolation) fail(ErrorKind::Input, at + ": unknown interpolation " + quoted(src.interpolation));
  s.interpolation = *interpolation;
  s.width = size_t(components_of(path));
  if (path == AnimatedPath::Weights) {
    s.width = morph_target_count(model, node);
    if (s.width == 0) fail(ErrorKind::Input, "animates weights of a node whose mesh has no morph targets");
  }
  const std::vector<float> times = read_float_accessor(model, src.input, 1);
  const std::vector<float> values = read_float_accessor(model, src.output, components_of(path));
  s.times.assign(times.begin(), times.end());
  s.values.assign(values.begin(), values.end());
  const std::string problem = sampler_problem(s);
  if (!problem.empty()) fail(ErrorKind::Input, at + " " + problem);
  return s;
}

}  // namespace

size_t morph_target_count(const tinygltf::Model& model, int node) {
  if (node < 0 || size_t(node) >= model.nodes.size()) return 0;
  const int mesh = model.nodes[size_t(node)].mesh;
  if (mesh < 0 || size_t(mesh) >= model.meshes.size()) return 0;
  size_t n = 0;
  for (const tinygltf::Primitive& p : model.meshes[size_t(mesh)].primitives) n = std::max(n, p.targets.size());
  return n;
}

std::vector<AnimationSummary> summarize(const tinygltf::Model& model, const std::vector<Animation>& animations) {
  std::vector<AnimationSummary> out;
  for (const Animation& a : animations) {
    AnimationSummary s;
    s.name = a.name;
    s.start = a.start();
    s.end = a.end();
    s.channels = a.channels.size();
    // Per target node, in first-channel order, the paths animated.
    std::vector<std::pair<int, std::string>> targets;
    for (const AnimationChannel& c : a.channels) {
      auto it = std::find_if(targets.begin(), targets.end(), [&](const auto& t) { return t.first == c.node; });
      if (it == targets.end()) it = targets.insert(targets.end(), {c.node, ""});
      it->second += (it->second.empty() ? "" : ", ") + std::string(to_string(c.path));
    }
    for (const auto& [node, paths] : targets) {
      const std::string& name = model.nodes[size_t(node)].name;
      s.targets += (s.targets.empty() ? "" : ", ") + std::string("nodes[") + std::to_string(node) + "]" +
                   (name.empty() ? "" : " " + quoted(name)) + " (" + paths + ")";
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Animation> read_animations(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  std::vector<Animation> out;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& src = model.animations[a];
    Animation anim;
    const std::string where = "animations[" + std::to_string(a) + "]";
    anim.name = src.name.empty() ? where : src.name;
    for (size_t c = 0; c < src.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = src.channels[c];
      const std::string channel = where + ".channels[" + std::to_string(c) + "] (nodes[" +
                                  std::to_string(ch.target_node) + "]." + printable(ch.target_path) + ")";
      try {
        if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size())
          fail(ErrorKind::Input, "its target node does not exist");
        auto path = parse_path(ch.target_path);
        if (!path) fail(ErrorKind::Input, "path " + quoted(ch.target_path) + " is not one vkphong animates");
        if (model.nodes[size_t(ch.target_node)].matrix.size() == 16)
          fail(ErrorKind::Input, "its target node has a matrix, which glTF does not animate");
        AnimationChannel out_channel;
        out_channel.node = ch.target_node;
        out_channel.path = *path;
        out_channel.sampler = int(anim.samplers.size());
        anim.samplers.push_back(read_sampler(model, src, ch.sampler, *path, ch.target_node));
        anim.channels.push_back(out_channel);
      } catch (const Error& e) {
        warnings.push_back(one_line(channel + ": " + e.what() + "; the channel is ignored"));
      }
    }
    out.push_back(std::move(anim));
  }
  return out;
}

}  // namespace vkphong
