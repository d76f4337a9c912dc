#include "scene/gltf_materials.h"

#include <algorithm>
#include <cstdint>
#include <cmath>

#include "scene/gltf_values.h"
#include "util/error.h"

namespace vkphong {
namespace {

int texture_index(const tinygltf::Model& model, double index, const std::string& where) {
  if (index < 0 || index != std::floor(index) || size_t(index) >= model.textures.size())
    fail(ErrorKind::Input, where + ": textures[" + std::to_string(long(index)) + "] does not exist");
  return int(index);
}

// KHR_materials_common colour values: [r, g, b, a], [r, g, b], or a texture
// index ([i] or i): white times the texture (values.diffuse only; elsewhere
// the texture is not read and the colour is white, with a warning).
glm::dvec3 common_colour(const tinygltf::Model& model, const tinygltf::Value& values, const char* key,
                         const std::string& where, std::vector<std::string>& warnings, int* texture = nullptr) {
  if (!values.Has(key)) return glm::dvec3(0.0);
  const tinygltf::Value& v = values.Get(key);
  const std::string at = where + ".values." + key;
  if (v.IsNumber() || (v.IsArray() && v.ArrayLen() == 1)) {
    const double index = v.IsNumber() ? json_number(v, at) : json_numbers(v, 1, at)[0];
    if (texture) *texture = texture_index(model, index, at);
    else warnings.push_back(at + ": only values.diffuse reads a texture; using white");
    return glm::dvec3(1.0);
  }
  if (v.IsArray() && v.ArrayLen() == 3) return json_rgb(json_numbers(v, 3, at));
  return json_rgb(json_numbers(v, 4, at));
}

void apply_materials_common(const tinygltf::Model& model, const tinygltf::Value& ext, Material& m,
                            const std::string& where, std::vector<std::string>& warnings) {
  const std::string at = where + ".extensions.KHR_materials_common";
  std::string technique = "PHONG";
  if (ext.Has("technique")) {
    if (!ext.Get("technique").IsString()) fail(ErrorKind::Input, at + ".technique: expected a string");
    technique = ext.Get("technique").Get<std::string>();
  }
  m.lit = true;
  if (technique == "PHONG") m.specular_model = SpecularModel::Phong;
  else if (technique == "BLINN") m.specular_model = SpecularModel::Blinn;
  else if (technique == "LAMBERT") m.specular_model = SpecularModel::None;
  else if (technique == "CONSTANT") { m.specular_model = SpecularModel::None; m.lit = false; }
  else fail(ErrorKind::Input, at + ".technique: unknown value \"" + technique + "\" (PHONG, BLINN, LAMBERT, CONSTANT)");

  const tinygltf::Value& values = ext.Has("values") ? ext.Get("values") : tinygltf::Value();
  // The extension's defaults: every colour black, shininess 0, fully opaque.
  m.ambient = common_colour(model, values, "ambient", at, warnings);
  m.diffuse = common_colour(model, values, "diffuse", at, warnings, &m.map(MapSlot::Base).texture);
  m.specular = common_colour(model, values, "specular", at, warnings);
  m.emission = common_colour(model, values, "emission", at, warnings);
  // The texture multiplies the material colour, ambient included (as COLOR_0 does).
  m.shininess = 0.0;
  if (values.Has("shininess")) {
    const tinygltf::Value& s = values.Get("shininess");
    m.shininess = s.IsArray() ? json_numbers(s, 1, at + ".values.shininess")[0] : json_number(s, at + ".values.shininess");
  }
  if (m.shininess < 0.0) fail(ErrorKind::Input, at + ".values.shininess: negative");
  if (values.Has("transparency")) {
    const tinygltf::Value& t = values.Get("transparency");
    m.opacity = t.IsArray() ? json_numbers(t, 1, at + ".values.transparency")[0] : json_number(t, at + ".values.transparency");
  }
  if (m.specular_model == SpecularModel::None) m.specular = glm::dvec3(0.0);
}

// KHR_texture_transform on a textureInfo: uv' = T * R * S * uv (scale, then
// rotation, then offset), and its texCoord override. R turns the image
// counter-clockwise as seen, which in glTF's v-down UV space is u' = c u + s v,
// v' = -s u + c v: the extension's worked example (offset [0, 1], rotation
// pi/2, scale 0.5 samples the lower-left quadrant), the TextureTransformTest
// sample, glTF-Sample-Viewer and three.js agree; the README's GLSL mat3 is the
// transpose (KhronosGroup/glTF#1563).
void apply_texture_transform(const tinygltf::ExtensionMap& extensions, TextureRef& ref, const std::string& where) {
  auto it = extensions.find("KHR_texture_transform");
  if (it == extensions.end()) return;
  const tinygltf::Value& t = it->second;
  const std::string at = where + ".extensions.KHR_texture_transform";
  glm::dvec2 offset(0.0), scale(1.0);
  double rotation = 0.0;
  if (t.Has("offset")) { auto o = json_numbers(t.Get("offset"), 2, at + ".offset"); offset = {o[0], o[1]}; }
  if (t.Has("scale")) { auto s = json_numbers(t.Get("scale"), 2, at + ".scale"); scale = {s[0], s[1]}; }
  if (t.Has("rotation")) rotation = json_number(t.Get("rotation"), at + ".rotation");
  if (t.Has("texCoord")) {
    const double set = json_number(t.Get("texCoord"), at + ".texCoord");
    if (set < 0 || set != std::floor(set) || set > 7) fail(ErrorKind::Input, at + ".texCoord: expected 0 to 7");
    ref.texcoord = int(set);
  }
  const double c = std::cos(rotation), s = std::sin(rotation);
  // Column-major, as GLSL's mat3(...).
  const glm::dmat3 T(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::dmat3 R(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::dmat3 S(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  ref.uv_transform = T * R * S;
}

// A textureInfo (index, texCoord, its KHR_texture_transform) into `slot`.
// vkphong reads TEXCOORD_0 and TEXCOORD_1: a map on a higher set is dropped
// with a warning.
void set_map(const tinygltf::Model& model, Material& m, MapSlot slot, int index, int texcoord,
             const tinygltf::ExtensionMap& extensions, const std::string& at, std::vector<std::string>& warnings) {
  if (index < 0) return;
  TextureRef ref;
  ref.texture = texture_index(model, index, at + ".index");
  if (texcoord < 0) fail(ErrorKind::Input, at + ".texCoord: must be non-negative");
  ref.texcoord = texcoord;
  apply_texture_transform(extensions, ref, at);
  if (ref.texcoord > 1) {
    warnings.push_back(at + ": reads TEXCOORD_" + std::to_string(ref.texcoord) +
                       "; vkphong reads TEXCOORD_0 and TEXCOORD_1, so this " + to_string(slot) + " map is ignored");
    return;
  }
  m.map(slot) = ref;
}

// A textureInfo inside an extension's JSON (not parsed by tinygltf).
void set_map_from_value(const tinygltf::Model& model, Material& m, MapSlot slot, const tinygltf::Value& info,
                        const std::string& at, std::vector<std::string>& warnings) {
  if (!info.IsObject() || !info.Has("index")) fail(ErrorKind::Input, at + ": expected a textureInfo with an index");
  const double index = json_number(info.Get("index"), at + ".index");
  const double set = info.Has("texCoord") ? json_number(info.Get("texCoord"), at + ".texCoord") : 0.0;
  if (set != std::floor(set) || set < 0 || set > 7) fail(ErrorKind::Input, at + ".texCoord: expected 0 to 7");
  tinygltf::ExtensionMap extensions;
  if (info.Has("extensions") && info.Get("extensions").IsObject())
    for (const std::string& key : info.Get("extensions").Keys()) extensions[key] = info.Get("extensions").Get(key);
  set_map(model, m, slot, texture_index(model, index, at + ".index"), int(set), extensions, at, warnings);
}

// The mapped parameters (pbr_mapping.h), Blinn, lit.
void apply_phong(const PhongFromPbr& p, Material& m) {
  set_phong_parameters(p, m);
  m.specular_model = SpecularModel::Blinn;
  m.lit = true;
}

void apply_pbr(const tinygltf::Model& model, const tinygltf::Material& src, Material& m, const std::string& where,
               std::vector<std::string>& warnings) {
  const auto& pbr = src.pbrMetallicRoughness;
  const std::string at = where + ".pbrMetallicRoughness";
  set_map(model, m, MapSlot::Base, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
          pbr.baseColorTexture.extensions, at + ".baseColorTexture", warnings);
  set_map(model, m, MapSlot::Params, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
          pbr.metallicRoughnessTexture.extensions, at + ".metallicRoughnessTexture", warnings);
  glm::dvec3 base(1.0);
  if (pbr.baseColorFactor.size() >= 3) base = {pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]};
  if (pbr.baseColorFactor.size() == 4) m.opacity = pbr.baseColorFactor[3];
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  apply_phong(phong_from_metallic_roughness(base, metallic, pbr.roughnessFactor), m);
  m.texel_model = TexelModel::MetallicRoughness;
  m.pbr_colour = base;
  m.metallic = metallic;
  m.roughness = pbr.roughnessFactor;
}

// KHR_materials_pbrSpecularGlossiness through the same lobe fit as
// metallic-roughness (pbr_mapping.h): F0 = specularFactor (x texel.rgb),
// roughness = 1 - glossiness, kd = diffuseFactor (x diffuseTexture) x (1 - max F0).
void apply_specular_glossiness(const tinygltf::Model& model, const tinygltf::Value& ext, Material& m,
                               const std::string& where, std::vector<std::string>& warnings) {
  const std::string at = where + ".extensions.KHR_materials_pbrSpecularGlossiness";
  glm::dvec3 diffuse(1.0), specular(1.0);
  double glossiness = 1.0;
  if (ext.Has("diffuseFactor")) {
    auto d = json_numbers(ext.Get("diffuseFactor"), 4, at + ".diffuseFactor");
    diffuse = json_rgb(d);
    m.opacity = d[3];
  }
  if (ext.Has("specularFactor")) specular = json_rgb(json_numbers(ext.Get("specularFactor"), 3, at + ".specularFactor"));
  if (ext.Has("glossinessFactor")) glossiness = json_number(ext.Get("glossinessFactor"), at + ".glossinessFactor");
  glossiness = std::clamp(glossiness, 0.0, 1.0);
  if (ext.Has("diffuseTexture"))
    set_map_from_value(model, m, MapSlot::Base, ext.Get("diffuseTexture"), at + ".diffuseTexture", warnings);
  if (ext.Has("specularGlossinessTexture"))
    set_map_from_value(model, m, MapSlot::Params, ext.Get("specularGlossinessTexture"),
                       at + ".specularGlossinessTexture", warnings);
  apply_phong(phong_from_specular_glossiness(diffuse, specular, glossiness), m);
  m.texel_model = TexelModel::SpecularGlossiness;
  m.pbr_colour = diffuse;
  m.pbr_specular = specular;
  m.glossiness = glossiness;
}

// The core maps every material may carry: emissive, occlusion (strength), normal (scale).
void apply_core_maps(const tinygltf::Model& model, const tinygltf::Material& src, Material& m,
                     const std::string& where, std::vector<std::string>& warnings) {
  set_map(model, m, MapSlot::Emissive, src.emissiveTexture.index, src.emissiveTexture.texCoord,
          src.emissiveTexture.extensions, where + ".emissiveTexture", warnings);
  set_map(model, m, MapSlot::Occlusion, src.occlusionTexture.index, src.occlusionTexture.texCoord,
          src.occlusionTexture.extensions, where + ".occlusionTexture", warnings);
  set_map(model, m, MapSlot::Normal, src.normalTexture.index, src.normalTexture.texCoord,
          src.normalTexture.extensions, where + ".normalTexture", warnings);
  if (!std::isfinite(src.occlusionTexture.strength) || !std::isfinite(src.normalTexture.scale))
    fail(ErrorKind::Input, where + ": occlusionTexture.strength and normalTexture.scale must be finite");
  m.occlusion_strength = std::clamp(src.occlusionTexture.strength, 0.0, 1.0);
  m.normal_scale = src.normalTexture.scale;
}

// KHR_materials_unlit: the base colour (diffuse for spec-gloss; x COLOR_0 x
// the base texel, alpha likewise) is all that is shown, as emission: no
// lights, no ambient, no other map.
void make_unlit(Material& m) {
  m.unlit = true;
  m.lit = false;
  m.diffuse = m.pbr_colour;
  m.ambient = m.specular = m.emission = glm::dvec3(0.0);
  m.specular_tinted = glm::dvec3(0.0);
  m.ambient_per_specular = 0.0;
  m.specular_model = SpecularModel::None;
  m.texel_model = TexelModel::Factors;  // the base texel multiplies kd, the colour shown
  for (const MapSlotInfo& map : kMapSlots)
    if (map.beyond_colour) m.map(map.slot) = TextureRef();
}

std::optional<ShadingModel> shading_extra(const tinygltf::Value& extras, const std::string& where) {
  if (!extras.IsObject() || !extras.Has("shading")) return std::nullopt;
  const tinygltf::Value& v = extras.Get("shading");
  const std::string at = where + ".extras.shading";
  if (!v.IsString()) fail(ErrorKind::Input, at + ": expected a string");
  auto model = parse_shading_model(v.Get<std::string>());
  if (!model) fail(ErrorKind::Input, at + ": unknown value \"" + v.Get<std::string>() + "\" (" + shading_model_names() + ")");
  return model;
}

// extras.kt / nt / eta (the transmitted term) and extras.specularWeight.
void apply_lighting_extras(const tinygltf::Value& extras, Material& m, const std::string& where) {
  if (!extras.IsObject()) return;
  const std::string at = where + ".extras";
  if (extras.Has("kt")) {
    const tinygltf::Value& kt = extras.Get("kt");
    m.transmission = kt.IsArray() ? json_rgb(json_numbers(kt, 3, at + ".kt")) : glm::dvec3(json_number(kt, at + ".kt"));
    if (m.transmission.x < 0.0 || m.transmission.y < 0.0 || m.transmission.z < 0.0)
      fail(ErrorKind::Input, at + ".kt: must be non-negative");
  }
  if (extras.Has("nt")) {
    m.transmission_exponent = json_number(extras.Get("nt"), at + ".nt");
    if (m.transmission_exponent < 0.0) fail(ErrorKind::Input, at + ".nt: must be non-negative");
  }
  if (extras.Has("eta")) {
    auto eta = json_numbers(extras.Get("eta"), 2, at + ".eta");
    if (!(eta[0] > 0.0) || !(eta[1] > 0.0)) fail(ErrorKind::Input, at + ".eta: refraction indices must be positive");
    m.eta1 = eta[0];
    m.eta2 = eta[1];
  }
  if (extras.Has("specularWeight")) {
    const tinygltf::Value& w = extras.Get("specularWeight");
    const std::string value = w.IsString() ? w.Get<std::string>() : std::string();
    if (value == "schlick") m.schlick_weight = true;
    else if (value == "constant") m.schlick_weight = false;
    else fail(ErrorKind::Input, at + ".specularWeight: unknown value \"" + value + "\" (constant, schlick)");
  }
}

}  // namespace

Material convert_material(const tinygltf::Model& model, int index, std::vector<std::string>& warnings) {
  const tinygltf::Material& src = model.materials[size_t(index)];
  const std::string where = "materials[" + std::to_string(index) + "]";
  Material m;
  m.name = src.name.empty() ? where : src.name;
  auto common = src.extensions.find("KHR_materials_common");
  auto spec_gloss = src.extensions.find("KHR_materials_pbrSpecularGlossiness");
  if (common != src.extensions.end())
    apply_materials_common(model, common->second, m, where, warnings);
  else if (spec_gloss != src.extensions.end())
    apply_specular_glossiness(model, spec_gloss->second, m, where, warnings);
  else
    apply_pbr(model, src, m, where, warnings);
  apply_core_maps(model, src, m, where, warnings);
  if (src.alphaMode.empty() || src.alphaMode == "OPAQUE") m.alpha_mode = AlphaMode::Opaque;
  else if (src.alphaMode == "MASK") m.alpha_mode = AlphaMode::Mask;
  else if (src.alphaMode == "BLEND") m.alpha_mode = AlphaMode::Blend;
  else fail(ErrorKind::Input, where + ".alphaMode: unknown value \"" + src.alphaMode + "\" (OPAQUE, MASK, BLEND)");
  if (!std::isfinite(src.alphaCutoff) || src.alphaCutoff < 0.0)
    fail(ErrorKind::Input, where + ".alphaCutoff: must be finite and non-negative");
  m.alpha_cutoff = src.alphaCutoff;
  if (common == src.extensions.end() && src.emissiveFactor.size() == 3) {
    double strength = 1.0;
    auto es = src.extensions.find("KHR_materials_emissive_strength");
    if (es != src.extensions.end() && es->second.Has("emissiveStrength"))
      strength = json_number(es->second.Get("emissiveStrength"),
                        where + ".extensions.KHR_materials_emissive_strength.emissiveStrength");
    m.emission = json_rgb(src.emissiveFactor) * strength;
  }
  if (src.extensions.count("KHR_materials_unlit") && common == src.extensions.end()) make_unlit(m);
  m.double_sided = src.doubleSided;
  m.shading = shading_extra(src.extras, where);
  apply_lighting_extras(src.extras, m, where);
  return m;
}

namespace {

// The filters and wraps texture `src` samples with (glTF's defaults where it names no sampler).
void apply_texture_sampler(const tinygltf::Model& model, const tinygltf::Texture& src, const std::string& where,
                           Texture& t) {
  if (src.sampler < 0) return;
  if (size_t(src.sampler) >= model.samplers.size())
    fail(ErrorKind::Input, where + ".sampler: samplers[" + std::to_string(src.sampler) + "] does not exist");
  const tinygltf::Sampler& s = model.samplers[size_t(src.sampler)];
  if (s.magFilter > 0) t.mag_filter = s.magFilter;
  if (s.minFilter > 0) t.min_filter = s.minFilter;
  t.wrap_s = s.wrapS;
  t.wrap_t = s.wrapT;
}

bool same_sampling(const Texture& a, const Texture& b) {
  return a.mag_filter == b.mag_filter && a.min_filter == b.min_filter && a.wrap_s == b.wrap_s && a.wrap_t == b.wrap_t;
}

// Per glTF texture, the earlier texture with the same image and sampling it
// repeats, or -1 (Texture::same_as). A texture whose source or sampler does
// not exist repeats none and is repeated by none: convert_textures names it.
std::vector<int> repeated_textures(const tinygltf::Model& model) {
  std::vector<Texture> sampling(model.textures.size());
  std::vector<bool> valid(model.textures.size(), false);
  std::vector<int> same_as(model.textures.size(), -1);
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& src = model.textures[i];
    valid[i] = src.source >= 0 && size_t(src.source) < model.images.size() && size_t(src.sampler + 1) <= model.samplers.size();
    if (!valid[i]) continue;
    apply_texture_sampler(model, src, "textures[" + std::to_string(i) + "]", sampling[i]);
    for (size_t j = 0; j < i && same_as[i] < 0; ++j)
      if (valid[j] && same_as[j] < 0 && model.textures[j].source == src.source && same_sampling(sampling[j], sampling[i]))
        same_as[i] = int(j);
  }
  return same_as;
}

// Texture t's RGBA8 texels from a decoded image: moved when `take` (the image's
// last reader), copied otherwise; other layouts widened to RGBA8.
void texels_from_decoded_image(tinygltf::Image& img, int index, bool take, Texture& t) {
  const std::string at = "images[" + std::to_string(index) + "]";
  const int comps = img.component, bytes = img.bits / 8;
  if (img.width <= 0 || img.height <= 0 || comps < 1 || comps > 4 || (bytes != 1 && bytes != 2) ||
      img.image.size() < size_t(img.width) * size_t(img.height) * size_t(comps) * size_t(bytes))
    fail(ErrorKind::Input, at + ": the image is missing or could not be decoded (PNG and JPEG are read)");
  t.width = img.width;
  t.height = img.height;
  const size_t pixels = size_t(t.width) * size_t(t.height);
  if (comps == 4 && bytes == 1) {  // what vkphong's own decoders give: no pass per texel
    if (take) {
      t.rgba = std::move(img.image);
      t.rgba.resize(pixels * 4);
      img.image = {};  // moved from: empty, so no later reader mistakes it for texels
    } else {
      t.rgba.assign(img.image.begin(), img.image.begin() + std::ptrdiff_t(pixels * 4));
    }
  } else {
    t.rgba.resize(pixels * 4);
    for (size_t p = 0; p < pixels; ++p) {
      uint8_t c[4] = {0, 0, 0, 255};
      for (int k = 0; k < comps; ++k) {
        const size_t o = (p * size_t(comps) + size_t(k)) * size_t(bytes);
        c[k] = bytes == 1 ? img.image[o] : img.image[o + 1];  // 16-bit: little-endian high byte
      }
      if (comps == 1) c[1] = c[2] = c[0];                       // grey
      if (comps == 2) { c[3] = c[1]; c[1] = c[2] = c[0]; }      // grey + alpha
      std::copy(c, c + 4, t.rgba.begin() + std::ptrdiff_t(p * 4));
    }
  }
}

}  // namespace

std::vector<Texture> convert_textures(tinygltf::Model& model,
                                      const std::vector<std::shared_ptr<const EncodedTexels>>& encoded) {
  // The last texture that reads an image takes its texels instead of a copy: a
  // texture-heavy file would otherwise hold every decoded image twice until the
  // model is freed. A texture that repeats an earlier one reads none.
  const std::vector<int> same_as = repeated_textures(model);
  std::vector<size_t> last_reader(model.images.size(), SIZE_MAX);
  for (size_t i = 0; i < model.textures.size(); ++i)
    if (same_as[i] < 0 && model.textures[i].source >= 0 && size_t(model.textures[i].source) < model.images.size())
      last_reader[size_t(model.textures[i].source)] = i;
  std::vector<Texture> out;
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& src = model.textures[i];
    const std::string where = "textures[" + std::to_string(i) + "]";
    Texture t;
    t.name = src.name.empty() ? where : src.name;
    if (src.source < 0 || size_t(src.source) >= model.images.size())
      fail(ErrorKind::Input, where + ".source: images[" + std::to_string(src.source) + "] does not exist");
    if (same_as[i] >= 0) {  // the texels are texture same_as's
      apply_texture_sampler(model, src, where, t);
      t.width = out[size_t(same_as[i])].width;
      t.height = out[size_t(same_as[i])].height;
      t.same_as = same_as[i];
      out.push_back(std::move(t));
      continue;
    }
    tinygltf::Image& img = model.images[size_t(src.source)];
    if (size_t(src.source) < encoded.size() && encoded[size_t(src.source)]) {  // decoded by the upload
      t.width = img.width;
      t.height = img.height;
      t.encoded = encoded[size_t(src.source)];
      apply_texture_sampler(model, src, where, t);
      out.push_back(std::move(t));
      continue;
    }
    texels_from_decoded_image(img, src.source, last_reader[size_t(src.source)] == i, t);
    apply_texture_sampler(model, src, where, t);
    out.push_back(std::move(t));
  }
  return out;
}

void assign_texture_encodings(std::vector<Texture>& textures, std::vector<Material>& materials) {
  // A texture repeating an earlier one is read as that one (Texture::same_as).
  for (Material& m : materials)
    for (int s = 0; s < kMapSlotCount; ++s)
      if (m.maps[s].present() && textures[size_t(m.maps[s].texture)].same_as >= 0)
        m.maps[s].texture = textures[size_t(m.maps[s].texture)].same_as;
  // Per glTF texture: read by a colour map (sRGB) or by a data map (linear).
  std::vector<bool> colour(textures.size(), false), data(textures.size(), false);
  // kMapSlots' data column; but specularGlossinessTexture's rgb is sRGB.
  auto data_slot = [&](const Material& m, int slot) {
    return kMapSlots[slot].data &&
           !(slot == int(MapSlot::Params) && m.texel_model == TexelModel::SpecularGlossiness);
  };
  for (const Material& m : materials)
    for (int s = 0; s < kMapSlotCount; ++s)
      if (m.maps[s].present()) (data_slot(m, s) ? data : colour)[size_t(m.maps[s].texture)] = true;
  std::vector<int> linear_copy(textures.size(), -1);
  for (size_t i = 0; i < textures.size(); ++i) {
    if (!data[i]) continue;
    if (!colour[i]) {
      textures[i].srgb = false;
      linear_copy[i] = int(i);
    } else {  // read both ways (rare): a linear copy for the data maps
      Texture copy = textures[i];
      copy.srgb = false;
      linear_copy[i] = int(textures.size());
      textures.push_back(std::move(copy));
    }
  }
  for (Material& m : materials)
    for (int s = 0; s < kMapSlotCount; ++s)
      if (m.maps[s].present() && data_slot(m, s)) m.maps[s].texture = linear_copy[size_t(m.maps[s].texture)];
}

}  // namespace vkphong
