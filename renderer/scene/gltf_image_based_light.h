// EXT_lights_image_based (the Khronos glTF repository's
// extensions/2.0/Vendor/EXT_lights_image_based): the file's own environment
// light, as vkphong's equirectangular EnvironmentMap (docs/scene-format.md,
// "Environment light"). The first mip's six cube faces are resampled into the
// map; the device then prefilters it and projects its SH9 as for any map, so
// the reflections and the diffuse term come from the same radiance and the
// CPU reference integrates that same map. The file's irradianceCoefficients
// are checked (9 x 3 finite numbers) but not used: the extension does not fix
// their normalisation (radiance or irradiance, with or without 1/pi).
#pragma once

#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <tiny_gltf.h>

#include "image/environment_map.h"
#include "scene/gltf_file_access.h"
#include "scene/gltf_images.h"

namespace vkphong {

// Every light of the root extensions.EXT_lights_image_based.lights, in order,
// rotated by its `rotation` and scaled by its `intensity`; none without the
// extension. A malformed light (a count, an index, a face size, a number out
// of range) is an Error(Input) naming the member.
std::vector<std::shared_ptr<const EnvironmentMap>> read_image_based_lights(const tinygltf::Model& model,
                                                                           const SceneFolder& folder,
                                                                           const ImageLimits& limits);

// The light scenes[scene].extensions.EXT_lights_image_based.light names, or
// -1; an index outside `count` lights is an Error(Input).
int scene_image_based_light(const tinygltf::Model& model, int scene, size_t count);

// The map of six square faces (+X, -X, +Y, -Y, +Z, -Z; linear RGB, rows top
// first, `size` x `size`) in the OpenGL cube-map convention, `width` x width/2
// (nearest face texel), the map's direction d reading the cube along turn d,
// every texel times `scale`.
EnvironmentMap equirect_from_cube_faces(const std::vector<std::vector<float>>& faces, int size, int width,
                                        const glm::dquat& turn = glm::dquat(1.0, 0.0, 0.0, 0.0), double scale = 1.0);

}  // namespace vkphong
