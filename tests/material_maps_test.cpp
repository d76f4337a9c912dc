// The material maps on the device against closed forms and the CPU reference
// (reference/material_maps.h): a square filling an orthographic view, each map
// a 2x1 NEAREST texture whose two texels cover the left and right halves.
// Every pixel's AOV terms are compared with reference::shade() of the
// material after reference::apply_maps() at that pixel's point.
//
// Tolerances: data maps (metallic-roughness, occlusion, normal) are UNORM,
// exact n/255 on both sides: 1e-4 relative + 1e-5 (the fp32 model, as the
// closed-form plane tests). Colour maps are sRGB: lavapipe's decode differs
// from the exact curve by up to 2.1e-3 (measured in texture_alpha_test), so
// terms scaled by an sRGB texel get 3e-3 absolute.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "device_fixture.h"
#include "gltf_writer.h"
#include "png_data.h"
#include "reference/lighting.h"
#include "reference/material_maps.h"
#include "requirements/requirements.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"

namespace vkphong::test {
namespace {

using nlohmann::json;

constexpr int kSize = 64;
const char* const kTerms[5] = {"emission", "ambient", "diffuse", "specular", "transmitted"};

// A 2x1 RGBA8 texture: the left texel, then the right.
struct Texture2 {
  std::vector<unsigned char> left, right;
};

struct QuadScene {
  json material;
  std::vector<Texture2> textures;  // textures[i] is glTF texture i
  bool uv1_flipped = true;         // TEXCOORD_1 is TEXCOORD_0 mirrored left-right
  std::vector<float> tangent;      // TANGENT for every vertex (4 numbers), or empty
  json light = {{"type", "directional"}, {"intensity", 1.0}};
  json light_rotation = {0, 0, 0, 1};  // the light's node: points along -Z
  glm::dvec3 ambient{0.3, 0.3, 0.3};
  json sampler = {{"magFilter", 9728}, {"minFilter", 9728}};  // NEAREST, REPEAT
};

// The square [-1, 1]^2 at z = 0 facing +Z; TEXCOORD_0 (0, 0) at the top left,
// (1, 1) at the bottom right; an orthographic camera on +Z seeing it exactly.
std::string write_quad(const std::string& path, const QuadScene& q) {
  const float p[] = {-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0};
  const float n[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uv0[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const float uv1[] = {1, 0, 0, 0, 0, 1, 1, 1};
  const uint16_t idx[] = {0, 3, 2, 0, 2, 1, 0, 0};  // padded to 4 bytes
  std::vector<unsigned char> bin;
  auto append = [&](const void* data, size_t bytes) {
    const size_t offset = bin.size();
    bin.insert(bin.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
    return offset;
  };
  json doc;
  doc["asset"] = {{"version", "2.0"}};
  doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                           "KHR_materials_pbrSpecularGlossiness"};
  json views = json::array(), accessors = json::array(), attributes;
  auto add = [&](const void* data, size_t bytes, int type, const char* kind, int count, const char* name) {
    views.push_back({{"buffer", 0}, {"byteOffset", append(data, bytes)}, {"byteLength", bytes}});
    json a = {{"bufferView", views.size() - 1}, {"componentType", type}, {"count", count}, {"type", kind}};
    if (std::string(name) == "POSITION") a["min"] = {-1, -1, 0}, a["max"] = {1, 1, 0};
    accessors.push_back(a);
    if (*name) attributes[name] = accessors.size() - 1;
  };
  add(idx, 12, 5123, "SCALAR", 6, "");
  append(idx + 6, 4);
  add(p, sizeof p, 5126, "VEC3", 4, "POSITION");
  add(n, sizeof n, 5126, "VEC3", 4, "NORMAL");
  add(uv0, sizeof uv0, 5126, "VEC2", 4, "TEXCOORD_0");
  add(q.uv1_flipped ? uv1 : uv0, sizeof uv1, 5126, "VEC2", 4, "TEXCOORD_1");
  if (!q.tangent.empty()) {
    std::vector<float> t;
    for (int i = 0; i < 4; ++i) t.insert(t.end(), q.tangent.begin(), q.tangent.end());
    add(t.data(), t.size() * 4, 5126, "VEC4", 4, "TANGENT");
  }
  doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  doc["bufferViews"] = views;
  doc["accessors"] = accessors;
  doc["meshes"] = {{{"primitives", {{{"attributes", attributes}, {"indices", 0}, {"material", 0}}}}}};
  doc["materials"] = {q.material};
  doc["images"] = json::array();
  doc["textures"] = json::array();
  for (size_t i = 0; i < q.textures.size(); ++i) {
    std::vector<unsigned char> rgba = q.textures[i].left;
    rgba.insert(rgba.end(), q.textures[i].right.begin(), q.textures[i].right.end());
    doc["images"].push_back({{"uri", png_data_uri(2, 1, rgba)}});
    doc["textures"].push_back({{"source", i}, {"sampler", 0}});
  }
  doc["samplers"] = {q.sampler};
  doc["cameras"] = {{{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}};
  doc["extensions"]["KHR_lights_punctual"]["lights"] = {q.light};
  doc["nodes"] = {{{"mesh", 0}},
                  {{"camera", 0}, {"translation", {0, 0, 3}}},
                  {{"rotation", q.light_rotation}, {"translation", {0, 0, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}};
  doc["scenes"] = {{{"nodes", {0, 1, 2}}, {"extras", {{"ambient", {q.ambient.x, q.ambient.y, q.ambient.z}}}}}};
  doc["scene"] = 0;
  return write_json(doc, path);
}

json info(int index, int texcoord = 0) { return {{"index", index}, {"texCoord", texcoord}}; }

// The linear value the GPU reads: sRGB-decoded for colour maps, n/255 for data maps.
glm::dvec4 decode(const std::vector<unsigned char>& t, bool srgb) {
  glm::dvec4 v;
  for (int c = 0; c < 4; ++c) v[c] = srgb && c < 3 ? srgb_to_linear(t[size_t(c)]) : t[size_t(c)] / 255.0;
  return v;
}

class MaterialMapsTest : public DeviceTest {
 protected:
  void SetUp() override {
    DeviceTest::SetUp();
    dir_ = make_temp_dir("maps");
  }

  Image render_quad(const QuadScene& q, ShadingModel model, Scene* loaded) {
    *loaded = load_gltf(write_quad(dir_ + "/quad.gltf", q));
    RenderSettings s;
    s.width = s.height = kSize;
    s.shading = model;
    s.aov = true;
    return render(*loaded, s).image;
  }

  // Compares every pixel centre at least 0.1 from the texel edge (u = 0.5)
  // with the reference; `texels(left)` gives the texels there, `normal_of`
  // the shaded normal. Returns the worst absolute error of any term.
  template <typename Texels>
  double compare(const Image& img, const Scene& scene, Texels texels, double tolerance, const char* what,
                 glm::dvec4 tangent = glm::dvec4(1, 0, 0, 1)) {
    double worst = 0.0;
    int checked = 0;
    const Material& m = scene.materials[0];
    for (int y = 1; y < kSize; y += 3)
      for (int x = 1; x < kSize; x += 3) {
        const double u = (x + 0.5) / kSize;
        if (std::abs(u - 0.5) < 0.1) continue;
        const reference::MapTexels t = texels(u < 0.5);
        reference::SurfacePoint pt;
        pt.position = {-1.0 + 2.0 * u, 1.0 - 2.0 * (y + 0.5) / kSize, 0.0};
        pt.normal = m.has_map(MapSlot::Normal)
                        ? reference::apply_normal_map({0, 0, 1}, tangent, t.normal, m.normal_scale)
                        : glm::dvec3(0, 0, 1);
        const reference::LightingTerms want = reference::shade(reference::apply_maps(m, t), scene.lights, scene.ambient,
                                                               pt, homogeneous_eye(scene.cameras[0]));
        const glm::dvec3 terms[5] = {want.emission, want.ambient, want.diffuse, want.specular, want.transmitted};
        for (int k = 0; k < 5; ++k)
          for (int c = 0; c < 3; ++c) {
            const double got = img.at(x, y, img.channel_index(std::string(kTerms[k]) + "." + "RGB"[c]));
            const double err = std::abs(got - terms[k][c]);
            worst = std::max(worst, err);
            EXPECT_LE(err, tolerance * (1.0 + std::abs(terms[k][c])))
                << what << ": " << kTerms[k] << "." << "RGB"[c] << " at " << x << "," << y << " want " << terms[k][c];
          }
        ++checked;
      }
    EXPECT_GT(checked, 300) << what;
    std::printf("%s: max abs error %.3g over %d pixels\n", what, worst, checked);
    return worst;
  }

  static double term(const Image& img, const char* layer, int c, int x, int y) {
    return img.at(x, y, img.channel_index(std::string(layer) + "." + "RGB"[c]));
  }

  std::string dir_;
};

// metallicRoughnessTexture: the left texel is fully metallic (b = 255), the
// right not (b = 0); g = 128 halves the roughness factor. Where metallic is 1
// there is no diffuse term and ks is the base colour; elsewhere kd is it.
TEST_F(MaterialMapsTest, MetallicTexelOfOneRemovesTheDiffuseTerm) {
  QuadScene q;
  q.material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.4, 1.0}}, {"metallicFactor", 1.0},
                                          {"roughnessFactor", 0.6}, {"metallicRoughnessTexture", info(0)}}}};
  q.textures = {{{0, 128, 255, 255}, {0, 128, 0, 255}}};
  for (ShadingModel model : {ShadingModel::Phong, ShadingModel::ReducedNormals}) {
    Scene scene;
    Image img = render_quad(q, model, &scene);
    compare(img, scene, [&](bool left) {
      reference::MapTexels t;
      t.params = decode(left ? q.textures[0].left : q.textures[0].right, false);
      return t;
    }, 1e-4, to_string(model));
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(term(img, "diffuse", c, 8, kSize / 2), 0.0f) << "metallic 1: no diffuse";
      EXPECT_GT(term(img, "diffuse", c, kSize - 8, kSize / 2), 0.1f) << "metallic 0: diffuse";
    }
  }
}

// emissiveTexture x emissiveFactor x emissiveStrength: a black texel emits
// nothing; sRGB 188 (0.5029) emits that times the factor, in every model.
TEST_F(MaterialMapsTest, EmissiveTexelScalesTheEmissionAndZeroEmitsNothing) {
  QuadScene q;
  q.material = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}}},
                {"emissiveFactor", {1.0, 0.5, 0.25}},
                {"emissiveTexture", info(0)},
                {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2.0}}}}}};
  q.textures = {{{0, 0, 0, 255}, {188, 188, 188, 255}}};
  for (ShadingModel model : kAllShadingModels) {
    Scene scene;
    Image img = render_quad(q, model, &scene);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(term(img, "emission", c, 8, kSize / 2), 0.0f) << to_string(model);
      const double want = glm::dvec3(2.0, 1.0, 0.5)[c] * srgb_to_linear(188);
      EXPECT_NEAR(term(img, "emission", c, kSize - 8, kSize / 2), want, 3e-3) << to_string(model);
    }
    if (model == ShadingModel::Phong)
      compare(img, scene, [&](bool left) {
        reference::MapTexels t;
        t.emissive = glm::dvec3(decode(left ? q.textures[0].left : q.textures[0].right, true));
        return t;
      }, 3e-3, "emissive, phong");
  }
}

// occlusionTexture scales the ambient term by 1 + strength (r - 1): r = 0 with
// strength 1 removes it, r = 128 leaves 128/255 of it; strength 0.5 halves that.
TEST_F(MaterialMapsTest, OcclusionScalesTheAmbientTermWithItsStrength) {
  for (double strength : {1.0, 0.5}) {
    QuadScene q;
    q.material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.7, 0.5, 1.0}}, {"metallicFactor", 0.0}}},
                  {"occlusionTexture", {{"index", 0}, {"strength", strength}}}};
    q.textures = {{{0, 255, 255, 255}, {128, 0, 0, 255}}};
    for (ShadingModel model : {ShadingModel::Phong, ShadingModel::Gouraud, ShadingModel::Flat}) {
      Scene scene;
      Image img = render_quad(q, model, &scene);
      for (int c = 0; c < 3; ++c) {
        const double full = 0.3 * scene.materials[0].ambient[c];  // Ia x ka (the derived mapping)
        EXPECT_NEAR(term(img, "ambient", c, 8, kSize / 2), full * (1.0 - strength), 1e-5) << to_string(model);
        EXPECT_NEAR(term(img, "ambient", c, kSize - 8, kSize / 2), full * (1.0 + strength * (128.0 / 255.0 - 1.0)), 1e-5)
            << to_string(model);
      }
      if (model == ShadingModel::Phong)
        compare(img, scene, [&](bool left) {
          reference::MapTexels t;
          t.occlusion = (left ? 0 : 128) / 255.0;
          return t;
        }, 1e-4, "occlusion, phong");
    }
  }
}

// normalTexture: the texel (128, 128, 255) is the unperturbed normal up to
// 8-bit rounding (2 x 128/255 - 1 = 0.0039); a tilted texel tilts the normal
// by the closed-form amount: with L along +Z, N.L = z / |(s x, s y, z)|. With
// TANGENT and without it (tangents generated from TEXCOORD_0) alike.
TEST_F(MaterialMapsTest, NormalMapTiltsTheNormalByTheClosedFormAmount) {
  const std::vector<unsigned char> flat = {128, 128, 255, 255}, tilted = {230, 128, 200, 255};
  for (bool with_tangent : {true, false}) {
    for (double scale : {1.0, 0.5}) {
      QuadScene q;
      q.material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}, {"metallicFactor", 0.0}}},
                    {"normalTexture", {{"index", 0}, {"scale", scale}}}};
      q.textures = {{flat, tilted}};
      if (with_tangent) q.tangent = {1, 0, 0, 1};
      Scene scene;
      Image img = render_quad(q, ShadingModel::Phong, &scene);
      const std::string what = std::string("normal map, ") + (with_tangent ? "TANGENT" : "generated") + ", scale " +
                               std::to_string(scale);
      compare(img, scene, [&](bool left) {
        reference::MapTexels t;
        t.normal = glm::dvec3(decode(left ? flat : tilted, false));
        return t;
      }, 1e-4, what.c_str());
      // Closed form of the diffuse term: kd x Il x N.L, kd = 0.96 x 0.8 (a dielectric's 1 - F0).
      const double kd = 0.96 * 0.8;
      const glm::dvec3 n = 2.0 * glm::dvec3(decode(tilted, false)) - 1.0;
      const double cosine = n.z / std::sqrt(scale * scale * (n.x * n.x + n.y * n.y) + n.z * n.z);
      EXPECT_NEAR(term(img, "diffuse", 0, kSize - 8, kSize / 2), kd * cosine, 1e-5) << what;
      const glm::dvec3 f = 2.0 * glm::dvec3(decode(flat, false)) - 1.0;
      EXPECT_NEAR(term(img, "diffuse", 0, 8, kSize / 2), kd * f.z / glm::length(glm::dvec3(scale * f.x, scale * f.y, f.z)),
                  1e-5) << what;
      EXPECT_NEAR(term(img, "diffuse", 0, 8, kSize / 2), kd, 1e-4) << what << ": the flat texel is (almost) no map";
    }
  }
}

// The bitangent's direction: a texel tilted along +y (green up the image) under
// a light from +Y is brighter; TANGENT's w = -1 mirrors it. Generated tangents
// agree with TANGENT (1, 0, 0, +1) on this quad (u right, v down).
TEST_F(MaterialMapsTest, NormalMapHandednessFollowsTangentW) {
  const std::vector<unsigned char> up = {128, 230, 200, 255};
  double diffuse[3];
  int i = 0;
  for (std::vector<float> tangent : {std::vector<float>{1, 0, 0, 1}, std::vector<float>{1, 0, 0, -1}, std::vector<float>{}}) {
    QuadScene q;
    q.material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}, {"metallicFactor", 0.0}}},
                  {"normalTexture", info(0)}};
    q.textures = {{up, up}};
    q.tangent = tangent;
    // Rotated -0.6 rad about X: the light travels along (0, -sin 0.6, -cos 0.6), i.e. comes from +Y.
    q.light_rotation = {std::sin(-0.3), 0, 0, std::cos(-0.3)};
    Scene scene;
    Image img = render_quad(q, ShadingModel::Phong, &scene);
    compare(img, scene, [&](bool) {
      reference::MapTexels t;
      t.normal = glm::dvec3(decode(up, false));
      return t;
    }, 1e-4, "handedness", tangent.empty() ? glm::dvec4(1, 0, 0, 1) : glm::dvec4(1, 0, 0, tangent[3]));
    diffuse[i++] = term(img, "diffuse", 0, kSize / 4, kSize / 2);
  }
  EXPECT_GT(diffuse[0], diffuse[1] + 0.1) << "w = +1 tilts towards +Y (the light)";
  EXPECT_NEAR(diffuse[2], diffuse[0], 1e-5) << "generated tangents: w = +1 here";
}

// TEXCOORD_1 selects the second set: it runs right to left, so the texel on
// the left half is the texture's right texel.
TEST_F(MaterialMapsTest, TexCoordOneSelectsTheSecondSet) {
  for (int set : {0, 1}) {
    QuadScene q;
    q.material = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"baseColorTexture", info(0, set)}}},
                  {"emissiveTexture", info(1, 1 - set)},
                  {"emissiveFactor", {1.0, 1.0, 1.0}}};
    q.textures = {{{255, 0, 0, 255}, {0, 255, 0, 255}}, {{0, 0, 255, 255}, {0, 0, 0, 255}}};
    Scene scene;
    Image img = render_quad(q, ShadingModel::Phong, &scene);
    const bool flipped = set == 1;
    // Base colour on the left half: red from set 0, green from set 1.
    EXPECT_GT(term(img, "diffuse", flipped ? 1 : 0, 8, kSize / 2), 0.5) << "set " << set;
    EXPECT_EQ(term(img, "diffuse", flipped ? 0 : 1, 8, kSize / 2), 0.0f) << "set " << set;
    // The emissive map on the other set: blue on the left for set 0 (emissive on set 1 is flipped).
    EXPECT_NEAR(term(img, "emission", 2, 8, kSize / 2), flipped ? 1.0 : 0.0, 1e-6) << "set " << set;
    compare(img, scene, [&](bool left) {
      reference::MapTexels t;
      const bool base_left = flipped ? !left : left, emissive_left = flipped ? left : !left;
      t.base = decode(base_left ? q.textures[0].left : q.textures[0].right, true);
      t.emissive = glm::dvec3(decode(emissive_left ? q.textures[1].left : q.textures[1].right, true));
      return t;
    }, 3e-3, set ? "TEXCOORD_1 base" : "TEXCOORD_0 base");
  }
}

// KHR_materials_pbrSpecularGlossiness: kd = diffuseFactor x diffuseTexture,
// ks = specularFactor x texel.rgb, n from 1 - glossinessFactor x texel.a.
TEST_F(MaterialMapsTest, SpecularGlossinessTexturesMapOntoKdKsAndN) {
  QuadScene q;
  q.material = {{"extensions", {{"KHR_materials_pbrSpecularGlossiness",
                                 {{"diffuseFactor", {0.9, 0.8, 0.7, 1.0}}, {"specularFactor", {1.0, 0.9, 0.8}},
                                  {"glossinessFactor", 0.9}, {"diffuseTexture", info(0)},
                                  {"specularGlossinessTexture", info(1)}}}}}};
  q.textures = {{{200, 150, 100, 255}, {40, 60, 80, 255}}, {{255, 255, 255, 200}, {30, 60, 90, 40}}};
  // A point light above the square, so the highlight varies across it.
  q.light = {{"type", "point"}, {"intensity", 3.0}};
  Scene scene;
  Image img = render_quad(q, ShadingModel::Phong, &scene);
  EXPECT_EQ(scene.materials[0].texel_model, TexelModel::SpecularGlossiness);
  EXPECT_TRUE(scene.textures[1].srgb) << "specularGlossinessTexture's rgb is sRGB";
  compare(img, scene, [&](bool left) {
    reference::MapTexels t;
    t.base = decode(left ? q.textures[0].left : q.textures[0].right, true);
    t.params = decode(left ? q.textures[1].left : q.textures[1].right, true);
    return t;
  }, 3e-3, "spec-gloss");
}

// Per-vertex models with maps (docs/scene-format.md): the vertices are lit with
// the untextured factors; per fragment the base texel scales ambient + diffuse,
// the emissive texel the emission. A LAMBERT square lit head-on by a
// directional light has the same ambient A, diffuse D and emission E at every
// point, so every model's closed form is E x e + (A + D) x b.
TEST_F(MaterialMapsTest, PerVertexModelsModulateTheVertexLightingPerFragment) {
  QuadScene q;
  q.material = {{"extensions", {{"KHR_materials_common",
                                 {{"technique", "LAMBERT"},
                                  {"values", {{"diffuse", {0}}, {"ambient", {0.5, 0.4, 0.3, 1.0}},
                                              {"emission", {0.5, 0.25, 1.0, 1.0}}}}}}}},
                {"emissiveTexture", info(1)}};
  q.textures = {{{255, 128, 64, 255}, {30, 200, 100, 255}}, {{0, 0, 0, 255}, {188, 100, 50, 255}}};
  const glm::dvec3 A = 0.3 * glm::dvec3(0.5, 0.4, 0.3), D(1.0), E(0.5, 0.25, 1.0);
  for (ShadingModel model : kAllShadingModels) {
    Scene scene;
    Image img = render_quad(q, model, &scene);
    auto want = [&](bool left) {
      const glm::dvec3 b(decode(left ? q.textures[0].left : q.textures[0].right, true));
      const glm::dvec3 e(decode(left ? q.textures[1].left : q.textures[1].right, true));
      return E * e + (A + D) * b;
    };
    if (model == ShadingModel::Flat) {
      // One texel per triangle, at its centroid's coordinates: the lower-left
      // triangle's u = 1/3 reads the left texels, the upper-right's u = 2/3 the right.
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(img.at(4, kSize - 4, c), want(true)[c], 3e-3) << "flat";
        EXPECT_NEAR(img.at(kSize - 4, 4, c), want(false)[c], 3e-3) << "flat";
      }
      continue;
    }
    for (int x : {8, kSize - 8})
      for (int y : {kSize / 4, kSize / 2, 3 * kSize / 4})
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(img.at(x, y, c), want(x < kSize / 2)[c], 3e-3) << to_string(model) << " at " << x << "," << y;
  }
}

// Per-vertex models read the params map at their vertices: a metallic texel
// of 1 at the left vertices (u = 0) and 0 at the right ones (u = 1, CLAMP)
// makes Gouraud's diffuse term kd x u across the square (barycentric
// interpolation of 0 and kd); flat reads it at each triangle's centroid.
TEST_F(MaterialMapsTest, PerVertexModelsReadTheParamsMapAtTheVertices) {
  QuadScene q;
  q.material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.6, 0.4, 1.0}}, {"metallicFactor", 1.0},
                                          {"metallicRoughnessTexture", info(0)}}}};
  q.textures = {{{0, 255, 255, 255}, {0, 255, 0, 255}}};
  q.sampler = {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33071}};
  for (ShadingModel model : {ShadingModel::Gouraud, ShadingModel::Flat}) {
    Scene scene;
    Image img = render_quad(q, model, &scene);
    for (int x = 4; x < kSize - 4; x += 7) {
      const double u = (x + 0.5) / kSize;
      for (int c = 0; c < 3; ++c) {
        const double kd = 0.96 * glm::dvec3(0.8, 0.6, 0.4)[c];  // metallic 0: (1 - 0.04) c
        if (model == ShadingModel::Flat) {
          // Lower-left triangle (centroid u = 1/3: metallic), upper-right (u = 2/3: not).
          EXPECT_NEAR(term(img, "diffuse", c, x, kSize - 2), 0.0, 1e-6) << "flat at " << x;
          EXPECT_NEAR(term(img, "diffuse", c, x, 1), kd, 1e-4) << "flat at " << x;
        } else {
          EXPECT_NEAR(term(img, "diffuse", c, x, kSize / 2), kd * u, 1e-4) << to_string(model) << " at " << x;
        }
      }
    }
  }
}

// A scene without maps specialises every map constant off (the lean shader);
// each map switches on only its own constant.
TEST_F(MaterialMapsTest, SpecializationSwitchesOnlyTheMapsInUse) {
  QuadScene q;
  q.material = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}};
  Scene plain = load_gltf(write_quad(dir_ + "/plain.gltf", q));
  Specialization s = analyse(plain, RenderSettings{}).specialization();
  for (const MapSlotInfo& map : kMapSlots) EXPECT_FALSE(s.uses(map.slot)) << map.name;
  q.material["occlusionTexture"] = info(0);
  q.textures = {{{0, 0, 0, 255}, {0, 0, 0, 255}}};
  Scene occluded = load_gltf(write_quad(dir_ + "/occluded.gltf", q));
  s = analyse(occluded, RenderSettings{}).specialization();
  for (const MapSlotInfo& map : kMapSlots) EXPECT_EQ(s.uses(map.slot), map.slot == MapSlot::Occlusion) << map.name;
  // The constant the shaders see is the row's.
  for (const Specialization::Constant& c : s.constants())
    if (c.name == "occlusion_maps") {
      EXPECT_EQ(c.value, 1u);
    }
  EXPECT_FALSE(occluded.textures[0].srgb) << "an occlusion map is linear data";
}

}  // namespace
}  // namespace vkphong::test
