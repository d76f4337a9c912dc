// Compressed geometry, decoded into plain buffers before the scene is built,
// so that the accessor reader (gltf_accessors) sees ordinary bufferViews:
//  - KHR_draco_mesh_compression (Debian's libdraco): each compressed
//    primitive's accessors are pointed at freshly decoded data;
//  - EXT_meshopt_compression / KHR_meshopt_compression (meshoptimizer's
//    decoders): each compressed bufferView is replaced by its decoded bytes.
// The compressed bytes are bounds checked before a decoder sees them, and the
// decoded sizes are the ones the file declares (count, byteStride), checked.
#pragma once

#include <tiny_gltf.h>

namespace vkphong {

void decode_meshopt_views(tinygltf::Model& model);
void decode_draco_primitives(tinygltf::Model& model);

// Whether this build decodes them (both libraries are optional at build time).
bool have_draco();
bool have_meshopt();

}  // namespace vkphong
