// The state animations drive: each node's local transform (TRS, or its fixed
// matrix) and morph target weights, and which animations a render plays.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/animation.h"

namespace vkphong {

struct NodePose {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit
  glm::dvec3 scale{1.0};
  std::optional<glm::dmat4> matrix;  // the node's "matrix" (never animated)
  std::vector<double> weights;       // morph target weights; empty: zero
  glm::dmat4 local() const;          // T * R * S, or the matrix
};

struct Pose {
  std::vector<NodePose> nodes;  // by glTF node index
};

// Applies each of `animation`'s channels at time `t` (seconds) to `pose`.
void apply_animation(const Animation& animation, double t, Pose& pose);

// --animation: the file's first (the default), one by index or name, all, or none (the rest pose).
struct AnimationChoice {
  enum class Kind { First, Index, Name, All, None };
  Kind kind = Kind::First;
  int index = 0;
  std::string name;
};
// "0", "walk", "all", "none"; a number is an index.
AnimationChoice parse_animation_choice(const std::string& s);
// The animations `choice` plays, by index into `animations` (a Usage error
// names the choice when the file has no such animation).
std::vector<int> chosen_animations(const AnimationChoice& choice, const std::vector<Animation>& animations);
// "animations[0] \"Walk\"" / "all 3 animations" / "no animation (the rest pose)": for messages.
std::string describe(const AnimationChoice& choice, const std::vector<Animation>& animations);

}  // namespace vkphong
