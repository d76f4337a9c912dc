#include "textured_quads.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace vkphong::test {

using nlohmann::json;

json lambert_textured(const std::string& alpha_mode, double transparency) {
  return {{"extensions", {{"KHR_materials_common",
                           {{"technique", "LAMBERT"}, {"values", {{"diffuse", {0}}, {"transparency", transparency}}}}}}},
          {"alphaMode", alpha_mode}};
}

std::string write_textured_quads(const std::string& path, const std::vector<TexturedQuad>& quads, const json& sampler,
                                 const TestTexture& texture) {
  std::vector<float> data;
  for (const TexturedQuad& q : quads) {
    const float zz = float(q.z), h = float(q.half);
    const float p[] = {-h, h, zz, h, h, zz, h, -h, zz, -h, -h, zz};
    const float n[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const float uv[] = {float(q.uv0.x), float(q.uv0.y), float(q.uv1.x), float(q.uv0.y),
                        float(q.uv1.x), float(q.uv1.y), float(q.uv0.x), float(q.uv1.y)};
    data.insert(data.end(), p, p + 12);
    data.insert(data.end(), n, n + 12);
    data.insert(data.end(), uv, uv + 8);
  }
  std::vector<unsigned char> bin(reinterpret_cast<unsigned char*>(data.data()),
                                 reinterpret_cast<unsigned char*>(data.data() + data.size()));
  const uint16_t idx[] = {0, 3, 2, 0, 2, 1};
  const size_t index_offset = bin.size();
  bin.insert(bin.end(), reinterpret_cast<const unsigned char*>(idx), reinterpret_cast<const unsigned char*>(idx) + 12);
  json doc;
  doc["asset"] = {{"version", "2.0"}};
  doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_common", "KHR_texture_transform"};
  doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  doc["bufferViews"] = json::array();
  doc["accessors"] = json::array();
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", 12}});
  doc["accessors"].push_back({{"bufferView", 0}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}});
  doc["meshes"] = json::array();
  doc["materials"] = json::array();
  doc["nodes"] = json::array();
  json roots = json::array();
  for (size_t k = 0; k < quads.size(); ++k) {
    const size_t base = k * 32 * 4;
    const int v = int(doc["bufferViews"].size());
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", base}, {"byteLength", 48}});
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", base + 48}, {"byteLength", 48}});
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", base + 96}, {"byteLength", 32}});
    const int a = int(doc["accessors"].size());
    doc["accessors"].push_back({{"bufferView", v}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                                {"min", {-quads[k].half, -quads[k].half, quads[k].z}},
                                {"max", {quads[k].half, quads[k].half, quads[k].z}}});
    doc["accessors"].push_back({{"bufferView", v + 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
    doc["accessors"].push_back({{"bufferView", v + 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    doc["materials"].push_back(quads[k].material);
    doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}, {"TEXCOORD_0", a + 2}}},
                                              {"indices", 0}, {"material", k}}}}});
    roots.push_back(int(doc["nodes"].size()));
    doc["nodes"].push_back({{"mesh", k}});
  }
  doc["images"] = {{{"uri", "data:image/png;base64," + base64(png_rgba(texture.width, texture.height, texture.rgba))}}};
  if (sampler.is_null()) {
    doc["textures"] = {{{"source", 0}}};
  } else {
    doc["samplers"] = {sampler};
    doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
  }
  doc["cameras"] = {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}};
  roots.push_back(int(doc["nodes"].size()));
  doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}});
  doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}, {"intensity", 1.0}}};
  roots.push_back(int(doc["nodes"].size()));
  doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["scenes"] = {{{"nodes", roots}}};
  doc["scene"] = 0;
  return write_json(doc, path);
}


}  // namespace vkphong::test
