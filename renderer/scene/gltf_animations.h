// glTF animations to vkphong Animations. A channel that cannot be used (its
// target node does not exist, an unknown path, a sampler whose times are not
// strictly increasing or not finite, counts that do not match its keys, an
// accessor that cannot be read) is dropped with one warning naming it
// ("animations[0].channels[2] (nodes[5].rotation): ..."); the rest animate.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/animation.h"
#include "scene/scene.h"

namespace vkphong {

std::vector<Animation> read_animations(const tinygltf::Model& model, std::vector<std::string>& warnings);

// What `info` lists of each animation.
std::vector<AnimationSummary> summarize(const tinygltf::Model& model, const std::vector<Animation>& animations);

// How many morph targets nodes[node]'s mesh has (0: no mesh, no targets).
size_t morph_target_count(const tinygltf::Model& model, int node);

}  // namespace vkphong
