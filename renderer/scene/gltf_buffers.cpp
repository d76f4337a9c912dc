#include "scene/gltf_buffers.h"

#include "scene/data_uri.h"
#include "scene/gltf_messages.h"
#include "util/error.h"

namespace vkphong {
namespace {

// Declared in the buffer, bytes unknown: accessors read zeros (as without a bufferView).
constexpr const char* kNoData = "vkphong:no-data";

bool meshopt_fallback(const tinygltf::Buffer& b) {
  return b.extensions.count("EXT_meshopt_compression") || b.extensions.count("KHR_meshopt_compression");
}

std::string sizes(size_t have, uint64_t want) {
  return std::to_string(have) + " bytes, and byteLength says " + std::to_string(want);
}

}  // namespace

void load_buffers(tinygltf::Model& model, const std::vector<DocumentSide::BufferSource>& sources,
                  const BufferSources& from, std::vector<std::string>& warnings) {
  for (size_t i = 0; i < model.buffers.size() && i < sources.size(); ++i) {
    tinygltf::Buffer& b = model.buffers[i];
    const DocumentSide::BufferSource& s = sources[i];
    const std::string where = "buffers[" + std::to_string(i) + "]";
    b.uri = s.uri;
    if (s.byte_length > from.max_file_bytes)
      fail(ErrorKind::Input, where + ".byteLength: " + std::to_string(s.byte_length) + " bytes is past the limit of " +
                                 std::to_string(from.max_file_bytes));
    if (!s.has_uri) {
      if (from.glb && i == 0 && from.bin) {
        if (from.bin_size < s.byte_length)
          fail(ErrorKind::Input, where + ": the GLB's BIN chunk holds " + sizes(from.bin_size, s.byte_length));
        b.data.assign(from.bin, from.bin + s.byte_length);
      } else {
        // Valid glTF (the data may come from an extension): what reads it reads zeros.
        b.extensions[kNoData] = tinygltf::Value(double(s.byte_length));
        if (!meshopt_fallback(b))
          warnings.push_back(where + " has no uri" + std::string(from.glb && i == 0 ? " and the GLB no BIN chunk" : "") +
                             ": its " + std::to_string(s.byte_length) + " bytes are read as zeros");
      }
      continue;
    }
    if (is_data_uri(s.uri)) {
      std::string why;
      auto decoded = decode_data_uri(s.uri, why);
      if (!decoded) fail(ErrorKind::Input, where + ".uri: " + why);
      if (decoded->bytes.size() < s.byte_length)
        fail(ErrorKind::Input, where + ".uri: the data: URI holds " + sizes(decoded->bytes.size(), s.byte_length));
      decoded->bytes.resize(size_t(s.byte_length));
      b.data = std::move(decoded->bytes);
      continue;
    }
    const auto path = from.folder->resolve(s.uri, where + ".uri");
    const std::string label = where + ".uri " + quoted(s.uri) + " (in " + from.folder->describe() + ")";
    const uint64_t size = regular_file_size(path, label);
    if (size < s.byte_length) fail(ErrorKind::Input, label + ": the file has " + sizes(size_t(size), s.byte_length));
    b.data = read_file_prefix(path, s.byte_length, label);
  }
}

ByteSpan buffer_view_bytes(const tinygltf::Model& model, int index, const std::string& user, bool zeros_allowed) {
  const std::string vat = "bufferViews[" + std::to_string(index) + "]";
  if (index < 0 || size_t(index) >= model.bufferViews.size()) fail(ErrorKind::Input, user + ": " + vat + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[size_t(index)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    fail(ErrorKind::Input, vat + ": buffer " + std::to_string(view.buffer) + " does not exist");
  const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
  const std::string unusable = unusable_reason(buffer.extensions);
  if (!unusable.empty()) fail(ErrorKind::Input, user + ": " + vat + ": " + unusable);
  auto no_data = buffer.extensions.find(kNoData);
  const size_t size = no_data != buffer.extensions.end() ? size_t(no_data->second.GetNumberAsDouble()) : buffer.data.size();
  if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
    fail(ErrorKind::Input, vat + ": bytes " + std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
                               " run past the end of buffers[" + std::to_string(view.buffer) + "] (" +
                               std::to_string(size) + " bytes)");
  if (no_data != buffer.extensions.end()) {
    if (!zeros_allowed)
      fail(ErrorKind::Input, user + ": " + vat + ": buffers[" + std::to_string(view.buffer) + "] has no data (no uri)");
    return {nullptr, view.byteLength};
  }
  return {buffer.data.data() + view.byteOffset, view.byteLength};
}

}  // namespace vkphong
