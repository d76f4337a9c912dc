// Each texture's image, chosen and decoded by vkphong (tinygltf only parses
// the JSON): the EXT_texture_webp source when there is one, else `source`
// (which is KHR_texture_basisu's fallback). The bytes come from a bufferView
// (its bounds checked before any decoder sees them), a data: URI or a file in
// the scene's folder (its size judged first). Only images a texture uses are
// read. A texture with no image vkphong can decode (no source, only KTX2, an
// unknown format) is drawn untextured (white) and named in one warning; a
// PNG, JPEG or WebP that is corrupt or too large is an error naming images[i].
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_file_access.h"
#include "scene/scene.h"

namespace vkphong {

struct ImageLimits {
  uint64_t max_pixels = 0;      // decoded pixels of one image
  uint64_t max_file_bytes = 0;  // encoded bytes of one image
};

// Images left encoded, their texels decoded where they are uploaded
// (LoadOptions::decode_at_upload): by image index, null for the others.
struct EncodedImages {
  std::string scene_label;  // the scene's path, which decode errors name first
  std::vector<std::shared_ptr<const EncodedTexels>> by_image;
};

// Fills model.images[i].image (RGBA8) for every image a texture uses and
// points every texture's `source` at a decoded image. With `keep_encoded`,
// a PNG, JPEG or WebP is not decoded: its size is read from its header (and
// checked), model.images[i] gets that size and no texels, and its bytes go
// to keep_encoded->by_image[i].
void decode_texture_images(tinygltf::Model& model, const SceneFolder& folder, const ImageLimits& limits,
                           std::vector<std::string>& warnings, EncodedImages* keep_encoded = nullptr);

// images[index]'s encoded bytes (bufferView, data: URI or file; sizes
// checked), for images no texture uses (gltf_image_based_light.h).
std::vector<unsigned char> gltf_image_bytes(const tinygltf::Model& model, int index, const SceneFolder& folder,
                                            const ImageLimits& limits);

}  // namespace vkphong
