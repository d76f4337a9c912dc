// The JSON pre-pass: the whole document is read once with nlohmann before
// tinygltf sees it, to
//  - refuse what is not glTF 2.0 in the user's words (not JSON or GLB, glTF 1.0,
//    a member of the wrong type: "meshes[0].primitives: expected an array of objects");
//  - take out of tinygltf's hands what it is stricter than the specification
//    about, or would read unchecked: every buffer's and image's data (loaded
//    afterwards by gltf_buffers / gltf_images with sizes checked first), index
//    accessors without a bufferView (zeros), accessors of unknown type (an
//    error only if used). The document handed to tinygltf is rewritten so that
//    tinygltf only converts JSON to its structs; restore() puts back what the
//    rewrite took out.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace vkphong {

// Marks an object of the model that is unusable and why: an accessor of an
// unknown type, a buffer without data. An Error is raised only if it is read.
inline constexpr const char* kUnusable = "vkphong:unusable";
// The reason `v` (a Buffer's or Accessor's extension map) is unusable, or "".
std::string unusable_reason(const tinygltf::ExtensionMap& extensions);

struct DocumentSide {
  struct BufferSource {
    bool has_uri = false;
    std::string uri;
    uint64_t byte_length = 0;
  };
  struct ImageSource {
    std::string uri;
    int buffer_view = -1;
    std::string mime_type;
  };
  std::vector<BufferSource> buffers;
  std::vector<ImageSource> images;
  std::vector<std::vector<int>> primitive_indices;        // [mesh][primitive]: accessor or -1
  std::map<size_t, std::string> unusable_accessors;       // index -> why
  // The root extensions.KHR_materials_common when it is an array (tinygltf
  // keeps object extensions only), as the sample models' MaterialsCommon files write it.
  tinygltf::Value common_lights;
};

struct NormalizedDocument {
  std::string json;  // what tinygltf parses
  DocumentSide side;
};

// `text` is the JSON (a .gltf, or a GLB's JSON chunk). Errors carry no file
// name ("meshes[0].primitives: ..."); the caller prefixes it.
NormalizedDocument normalize_document(const char* text, size_t size);

// After tinygltf parsed NormalizedDocument::json: what the rewrite took out.
void restore(tinygltf::Model& model, const DocumentSide& side);

}  // namespace vkphong
