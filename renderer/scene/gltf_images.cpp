#include "scene/gltf_images.h"

#include <algorithm>
#include <exception>
#include <map>
#include <optional>

#include "scene/data_uri.h"
#include "scene/gltf_buffers.h"
#include "scene/gltf_messages.h"
#include "scene/image_decode.h"
#include "util/error.h"
#include "util/parallel.h"

namespace vkphong {
namespace {

// An image's encoded bytes, wherever they are.
std::vector<unsigned char> encoded_bytes(const tinygltf::Model& model, int index, const SceneFolder& folder,
                                         const ImageLimits& limits) {
  const tinygltf::Image& img = model.images[size_t(index)];
  const std::string where = "images[" + std::to_string(index) + "]";
  if (img.bufferView >= 0) {
    const ByteSpan s = buffer_view_bytes(model, img.bufferView, where);
    return std::vector<unsigned char>(s.data, s.data + s.size);
  }
  if (img.uri.empty()) fail(ErrorKind::Input, where + ": has neither a uri nor a bufferView");
  if (is_data_uri(img.uri)) {
    std::string why;
    auto d = decode_data_uri(img.uri, why);
    if (!d) fail(ErrorKind::Input, where + ".uri: " + why);
    return std::move(d->bytes);
  }
  const auto path = folder.resolve(img.uri, where + ".uri");
  const std::string label = where + ".uri " + quoted(img.uri) + " (in " + folder.describe() + ")";
  const uint64_t size = regular_file_size(path, label);
  if (size > limits.max_file_bytes)
    fail(ErrorKind::Input, label + ": " + std::to_string(size) + " bytes is past the limit of " +
                               std::to_string(limits.max_file_bytes) + " bytes an image file");
  return read_file_prefix(path, size, label);
}

int extension_source(const tinygltf::Texture& t, const char* ext) {
  auto it = t.extensions.find(ext);
  if (it == t.extensions.end() || !it->second.IsObject() || !it->second.Has("source")) return -1;
  const tinygltf::Value& v = it->second.Get("source");
  return v.IsInt() ? v.Get<int>() : -2;
}

class TextureImages {
 public:
  TextureImages(tinygltf::Model& model, const SceneFolder& folder, const ImageLimits& limits, EncodedImages* keep)
      : model_(model), folder_(folder), limits_(limits), keep_(keep) {
    if (keep_) keep_->by_image.assign(model_.images.size(), nullptr);
  }

  // The image texture `t` draws with, or nullopt with `why` when there is none vkphong can decode.
  std::optional<int> choose(size_t t, std::string& why) {
    const tinygltf::Texture& tex = model_.textures[t];
    const std::string where = "textures[" + std::to_string(t) + "]";
    const int webp = extension_source(tex, "EXT_texture_webp");
    const int basisu = extension_source(tex, "KHR_texture_basisu");
    for (auto [index, member] : {std::pair{webp, ".extensions.EXT_texture_webp.source"}, std::pair{tex.source, ".source"}}) {
      if (index == -1) continue;
      if (index < 0 || size_t(index) >= model_.images.size())
        fail(ErrorKind::Input, where + member + ": images[" + std::to_string(index) + "] does not exist");
      const ImageFormat f = decode(index);
      if (decodable(f)) return index;
      why = "images[" + std::to_string(index) + "] is " + image_format_name(f);
      const std::string& mime = model_.images[size_t(index)].mimeType;
      if (!mime.empty()) why += " (mimeType " + quoted(mime) + ")";
    }
    if (why.empty())
      why = basisu >= 0 ? "only a KTX2 image (KHR_texture_basisu), which vkphong cannot decode" : "no image";
    return std::nullopt;
  }

 // Decodes, on every hardware thread, the image each texture tries first (EXT_texture_webp's,
  // else its source); choose() then finds them done. Failures are kept and raised by
  // choose() in texture order, so a file with several bad images reports the same one.
  void decode_first_choices() {
    std::vector<int> first;
    for (const tinygltf::Texture& tex : model_.textures) {
      const int webp = extension_source(tex, "EXT_texture_webp");
      const int index = webp != -1 ? webp : tex.source;
      if (index >= 0 && size_t(index) < model_.images.size() && !decoded_.count(index) &&
          std::find(first.begin(), first.end(), index) == first.end())
        first.push_back(index);
    }
    std::vector<Decoded> results(first.size());
    const auto errors = parallel_for(first.size(), [&](size_t i) { results[i] = read_and_decode(first[i]); });
    for (size_t i = 0; i < first.size(); ++i) decoded_[first[i]] = {std::move(results[i]), errors[i]};
  }

 private:
  struct Decoded {
    ImageFormat format = ImageFormat::Unknown;
    DecodedImage image;  // empty unless decodable(format); only its size when kept encoded
    std::shared_ptr<const EncodedTexels> encoded;  // kept encoded (keep_)
  };

  // Reads images[index] and decodes it when vkphong can; touches nothing shared
  // but reads of the model and the folder's list of resolved paths (which
  // locks), so several run at once.
  Decoded read_and_decode(int index) const {
    const std::string where = "images[" + std::to_string(index) + "]";
    std::vector<unsigned char> bytes = encoded_bytes(model_, index, folder_, limits_);
    Decoded d;
    d.format = sniff_image(bytes.data(), bytes.size());
    if (decodable(d.format)) {
      try {
        if (!keep_) {
          d.image = decode_image_bytes(bytes.data(), bytes.size(), limits_.max_pixels);
          return d;
        }
        read_image_size(bytes.data(), bytes.size(), limits_.max_pixels, d.image.width, d.image.height);
        d.encoded = std::make_shared<const EncodedTexels>(
            EncodedTexels{std::move(bytes), keep_->scene_label + ": " + where, limits_.max_pixels});
      } catch (const Error& e) {
        fail(e.kind(), where + ": " + e.what());
      }
    }
    return d;
  }

  // Decodes images[index] once (or takes what decode_first_choices made); the format its bytes are in.
  ImageFormat decode(int index) {
    auto done = formats_.find(index);
    if (done != formats_.end()) return done->second;
    Decoded d;
    auto early = decoded_.find(index);
    if (early != decoded_.end()) {
      if (early->second.error) std::rethrow_exception(early->second.error);
      d = std::move(early->second.result);
      decoded_.erase(early);
    } else {
      d = read_and_decode(index);
    }
    if (decodable(d.format)) {
      tinygltf::Image& img = model_.images[size_t(index)];
      img.width = d.image.width;
      img.height = d.image.height;
      img.component = 4;
      img.bits = 8;
      img.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
      img.image = std::move(d.image.rgba);
      if (d.encoded) keep_->by_image[size_t(index)] = std::move(d.encoded);
    }
    formats_[index] = d.format;
    return d.format;
  }

  struct Early {
    Decoded result;
    std::exception_ptr error;
  };

  tinygltf::Model& model_;
  const SceneFolder& folder_;
  const ImageLimits& limits_;
  EncodedImages* keep_;
  std::map<int, ImageFormat> formats_;
  std::map<int, Early> decoded_;
};

}  // namespace

void decode_texture_images(tinygltf::Model& model, const SceneFolder& folder, const ImageLimits& limits,
                           std::vector<std::string>& warnings, EncodedImages* keep_encoded) {
  TextureImages images(model, folder, limits, keep_encoded);
  images.decode_first_choices();
  std::string untextured;
  int white = -1;
  for (size_t t = 0; t < model.textures.size(); ++t) {
    std::string why;
    if (auto index = images.choose(t, why)) {
      model.textures[t].source = *index;
      continue;
    }
    if (white < 0) {
      // One white pixel: a texture without an image multiplies by 1.
      tinygltf::Image w;
      w.name = "vkphong: white";
      w.width = w.height = 1;
      w.component = 4;
      w.bits = 8;
      w.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
      w.image = {255, 255, 255, 255};
      white = int(model.images.size());
      model.images.push_back(std::move(w));
    }
    model.textures[t].source = white;
    untextured += (untextured.empty() ? "" : "; ") + ("textures[" + std::to_string(t) + "]: " + why);
  }
  if (!untextured.empty())
    warnings.push_back(one_line("drawn untextured (no PNG, JPEG or WebP image): " + untextured));
}

std::vector<unsigned char> gltf_image_bytes(const tinygltf::Model& model, int index, const SceneFolder& folder,
                                            const ImageLimits& limits) {
  return encoded_bytes(model, index, folder, limits);
}

}  // namespace vkphong
