#include "scene/pose.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {

glm::dmat4 NodePose::local() const {
  if (matrix) return *matrix;
  glm::dmat4 t(1.0);
  t[3] = glm::dvec4(translation, 1.0);
  return t * glm::mat4_cast(rotation) * glm::scale(glm::dmat4(1.0), scale);
}

void apply_animation(const Animation& animation, double t, Pose& pose) {
  for (const AnimationChannel& c : animation.channels) {
    if (c.node < 0 || size_t(c.node) >= pose.nodes.size()) continue;  // read_animations dropped these
    NodePose& node = pose.nodes[size_t(c.node)];
    const std::vector<double> v = sample(animation.samplers[size_t(c.sampler)], t, c.path == AnimatedPath::Rotation);
    switch (c.path) {
      case AnimatedPath::Translation: node.translation = glm::dvec3(v[0], v[1], v[2]); break;
      case AnimatedPath::Scale: node.scale = glm::dvec3(v[0], v[1], v[2]); break;
      case AnimatedPath::Rotation: node.rotation = glm::dquat(v[3], v[0], v[1], v[2]); break;  // glTF: x, y, z, w
      case AnimatedPath::Weights: node.weights = v; break;
    }
  }
}

AnimationChoice parse_animation_choice(const std::string& s) {
  AnimationChoice c;
  if (s == "all") c.kind = AnimationChoice::Kind::All;
  else if (s == "none") c.kind = AnimationChoice::Kind::None;
  else if (!s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos)
    c.kind = AnimationChoice::Kind::Index, c.index = std::stoi(s);
  else if (s.empty()) fail(ErrorKind::Usage, "--animation: expected an index, a name, all or none");
  else c.kind = AnimationChoice::Kind::Name, c.name = s;
  return c;
}

std::vector<int> chosen_animations(const AnimationChoice& choice, const std::vector<Animation>& animations) {
  using Kind = AnimationChoice::Kind;
  std::vector<int> out;
  switch (choice.kind) {
    case Kind::None: break;
    case Kind::First: if (!animations.empty()) out.push_back(0); break;
    case Kind::All: for (size_t i = 0; i < animations.size(); ++i) out.push_back(int(i)); break;
    case Kind::Index:
      if (size_t(choice.index) >= animations.size())
        fail(ErrorKind::Usage, "--animation " + std::to_string(choice.index) + ": the file has " +
                                   std::to_string(animations.size()) + " animation(s)");
      out.push_back(choice.index);
      break;
    case Kind::Name:
      for (size_t i = 0; i < animations.size(); ++i)
        if (animations[i].name == choice.name) out.push_back(int(i));
      if (out.empty()) fail(ErrorKind::Usage, "--animation " + quoted(choice.name) + ": the file has no animation of that name");
      out.resize(1);  // the first of that name
      break;
  }
  return out;
}

std::string describe(const AnimationChoice& choice, const std::vector<Animation>& animations) {
  const std::vector<int> chosen = chosen_animations(choice, animations);
  if (chosen.empty()) return "no animation (the rest pose)";
  if (choice.kind == AnimationChoice::Kind::All && chosen.size() > 1)
    return "all " + std::to_string(chosen.size()) + " animations";
  const int i = chosen[0];
  const std::string index = "animations[" + std::to_string(i) + "]";
  const std::string& name = animations[size_t(i)].name;
  return name == index ? index : index + " " + quoted(name);  // an unnamed one is listed by its index
}

}  // namespace vkphong
