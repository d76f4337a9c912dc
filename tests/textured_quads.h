// Textured squares for device tests: each a quad [-h, h]^2 at its z facing
// +Z with its own uv range and material, one texture (a PNG the test writes,
// as a data: URI) with any sampler, an orthographic camera on +Z seeing exactly
// [-1, 1]^2 and one directional light along -Z (Il = 1): a LAMBERT material
// with kd = the texel then shows the texel's linear colour. Written as glTF,
// so the test crosses the loader a user's file does.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf_writer.h"  // write_json
#include "png_data.h"  // base64, png_rgba, srgb_to_linear

namespace vkphong::test {

struct TestTexture {
  int width = 1, height = 1;
  std::vector<unsigned char> rgba;  // width x height x 4
};

struct TexturedQuad {
  double z = 0.0;
  glm::dvec2 uv0{0.0, 0.0}, uv1{1.0, 1.0};  // uv at the top-left and bottom-right corners
  nlohmann::json material;
  double half = 1.0;  // the square is [-half, half]^2: below 1 it has silhouette edges in view
};

// LAMBERT, kd = white x the texture (KHR_materials_common values.diffuse = [0]).
nlohmann::json lambert_textured(const std::string& alpha_mode = "OPAQUE", double transparency = 1.0);

// Writes the scene; `sampler` null: the texture has no sampler (glTF's defaults apply).
std::string write_textured_quads(const std::string& path, const std::vector<TexturedQuad>& quads,
                                 const nlohmann::json& sampler, const TestTexture& texture);

}  // namespace vkphong::test
