// What the GPU needs to skin a primitive (Primitive::skin): its bind-pose
// vertices and each vertex's joints and weights, read from JOINTS_n/WEIGHTS_n.
// Weights are normalised here, in the loader, to sum to 1 over every set
// (docs/scene-format.md, "Skins"), so the shaders only multiply and add.
#pragma once

#include <memory>
#include <string>

#include <tiny_gltf.h>

#include "scene/gltf_deform.h"
#include "scene/scene.h"

namespace vkphong {

// `placed` is the primitive as the loader finished it, skinned on the host
// (its indices, topology, texture coordinates, and whether it generated
// normals and tangents); `bind` its vertices before skinning (morphed).
// `mirrored`: the skin's first joint matrix mirrors (placed's winding and
// tangent handedness were flipped for it; the bind tangents are flipped too).
// `tangent_set`: the normal map's TEXCOORD_n, where tangents are generated.
// Vertices with more than kMaxSkinInfluences non-zero weights keep the largest
// ones (a warning line in `warnings`).
std::shared_ptr<const SkinBinding> skin_binding(const tinygltf::Model& model, const tinygltf::Primitive& src,
                                                const VertexArrays& bind, const MeshDeform& deform, bool mirrored,
                                                int tangent_set, const Primitive& placed, const std::string& at,
                                                std::vector<std::string>& warnings);

}  // namespace vkphong
