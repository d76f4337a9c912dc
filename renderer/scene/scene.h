// The scene as the lighting model sees it: world-space triangles, Phong
// materials, lights and cameras. Produced by the glTF loader, consumed by the
// renderer and the CPU reference. Knows nothing of Vulkan or of glTF.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/environment_map.h"
#include "scene/light_types.h"
#include "scene/map_slots.h"
#include "scene/shading_models.h"

namespace vkphong {

// "flat, gouraud, phong, hybrid, fast-phong, reduced-normals" (kShadingModels' names), for messages.
const char* shading_model_names();

// Which highlight term a material uses. None: LAMBERT and CONSTANT materials.
enum class SpecularModel : uint8_t { None, Phong, Blinn };

const char* to_string(ShadingModel m);
const char* to_string(SpecularModel m);
std::optional<ShadingModel> parse_shading_model(const std::string& s);
std::optional<SpecularModel> parse_specular_model(const std::string& s);

// glTF alphaMode. Opaque: alpha ignored (A = 1); Mask: fragments with
// alpha < alpha_cutoff are discarded; Blend: drawn after the opaque
// primitives, back to front, with "over" blending.
enum class AlphaMode : uint8_t { Opaque, Mask, Blend };
const char* to_string(AlphaMode m);

// A texture image's encoded bytes (PNG, JPEG or WebP), whose texels are
// decoded where they are uploaded (LoadOptions::decode_at_upload); `where`
// names it in a decode error ("scene.gltf: images[3]").
struct EncodedTexels {
  std::vector<unsigned char> bytes;
  std::string where;
  uint64_t max_pixels = 0;
};

// A glTF texture: its image decoded to RGBA8 and its sampler (glTF / OpenGL
// enum values). Colour maps (base colour, emissive, the spec-gloss maps) are
// sRGB-encoded; data maps (metallic-roughness, occlusion, normal) are linear.
struct Texture {
  std::string name;                 // e.g. "textures[0]"
  int width = 1, height = 1;
  std::vector<uint8_t> rgba;        // width x height x 4, rows top to bottom
  // Or, with rgba empty, the image still encoded: its size is read and checked,
  // its texels are decoded by the upload, straight into the device's memory.
  std::shared_ptr<const EncodedTexels> encoded;
  bool srgb = true;                 // false: the texels are linear data (sampled as UNORM)
  int mag_filter = 9729;            // LINEAR
  int min_filter = 9987;            // LINEAR_MIPMAP_LINEAR
  int wrap_s = 10497, wrap_t = 10497;  // REPEAT
  // An earlier texture with the same image and sampler settings (glTF files
  // repeat textures: CesiumMilkTruck's two share one image), or -1. Such a
  // texture holds no texels and no material reads it: the materials read
  // texture `same_as` instead, so the image is held, mipmapped and uploaded once.
  int same_as = -1;
};

// The material maps: MapSlot and its table kMapSlots (scene/map_slots.h).
inline const char* to_string(MapSlot s) { return map_slot_info(s).name; }

// One textureInfo: which texture, which TEXCOORD_n, and its KHR_texture_transform.
struct TextureRef {
  int texture = -1;                 // index into Scene::textures, -1 for none
  int texcoord = 0;                 // TEXCOORD_n (KHR_texture_transform may override); 0 or 1 are read
  glm::dmat3 uv_transform{1.0};     // KHR_texture_transform: T * R * S
  bool present() const { return texture >= 0; }
};

// How the texels of the Base and Params maps become kd, ks and n
// (docs/scene-format.md): Factors multiplies ambient and kd by the base texel
// (KHR_materials_common, untextured materials); the pbr models re-run their
// factor mapping per texel.
enum class TexelModel : uint8_t { Factors, MetallicRoughness, SpecularGlossiness };

// Phong parameters, already multiplied by their colours (scene-format.md).
// The vertex colour (COLOR_0) multiplies `ambient` and `diffuse` at shading time.
struct Material {
  std::string name;
  glm::dvec3 ambient{0.0};   // ka x material colour; multiplied by the scene's Ia
  glm::dvec3 diffuse{0.0};   // kd x material colour
  glm::dvec3 specular{0.0};  // ks x specular colour
  // How COLOR_0 (and, per vertex, the base texel) tints: kd' = kd color,
  // ks' = (ks - t) + t color, ka' = u + (ka - u) color with t = specular_tinted
  // and u = (ks - t) ambient_per_specular, the ambient's share of the untinted
  // highlight. The defaults tint ambient and diffuse only; the pbr mapping
  // tints a metal's highlight too (scene/pbr_mapping.h).
  glm::dvec3 specular_tinted{0.0};
  double ambient_per_specular = 0.0;
  glm::dvec3 ambient_untinted() const { return (specular - specular_tinted) * ambient_per_specular; }
  double shininess = 1.0;    // n, the specular exponent
  glm::dvec3 emission{0.0};
  SpecularModel specular_model = SpecularModel::Blinn;
  bool lit = true;                     // false: CONSTANT (emission + ambient only)
  // KHR_materials_unlit: the colour is diffuse x COLOR_0 (x the base texel),
  // as emission; no lights, no ambient, no other term.
  bool unlit = false;
  // With lit = false: COLOR_0 multiplies the emission too (the colour of
  // points and lines without normals, docs/scene-format.md).
  bool vertex_colored_emission = false;
  std::optional<ShadingModel> shading; // extras.shading; --shading overrides
  bool double_sided = false;
  double opacity = 1.0;
  // Transmitted light kt * max(N.H', 0)^nt, H' from eta = eta2/eta1
  // (material extras "kt", "nt", "eta": [eta1, eta2]).
  glm::dvec3 transmission{0.0};  // kt (a number is grey)
  double transmission_exponent = 1.0;  // nt
  double eta1 = 1.0, eta2 = 1.0;
  // extras.specularWeight "schlick": W(theta) = ks + (1 - ks)(1 - N.L)^5 replaces ks.
  bool schlick_weight = false;
  // The maps, by MapSlot. The base texel multiplies alpha too.
  TextureRef maps[kMapSlotCount];
  const TextureRef& map(MapSlot s) const { return maps[int(s)]; }
  TextureRef& map(MapSlot s) { return maps[int(s)]; }
  bool has_map(MapSlot s) const { return map(s).present(); }
  TexelModel texel_model = TexelModel::Factors;
  // The factors the pbr models map per texel (the fields above are their
  // values for a texel of 1). MetallicRoughness: base colour, metallic,
  // roughness; SpecularGlossiness: diffuse, specular, glossiness.
  glm::dvec3 pbr_colour{1.0}, pbr_specular{1.0};
  double metallic = 1.0, roughness = 1.0, glossiness = 1.0;
  double occlusion_strength = 1.0;  // occlusionTexture.strength
  double normal_scale = 1.0;        // normalTexture.scale
  AlphaMode alpha_mode = AlphaMode::Opaque;
  double alpha_cutoff = 0.5;
};

// Which floating-point width the lighting arithmetic uses on the GPU.
enum class Precision : uint8_t { Fp16, Fp32, Fp64 };
const char* to_string(Precision p);
std::optional<Precision> parse_precision(const std::string& s);

struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::dvec3 intensity{1.0};     // Il = colour x intensity, linear RGB
  glm::dvec3 position{0.0};      // world space (point, spot)
  glm::dvec3 direction{0, 0, -1};// world space, the way the light travels (unit)
  // Attenuation f(d). With `custom_attenuation`: 1 / (a0 + a1 d + a2 d^2).
  // Otherwise 1/d^2, times the KHR_lights_punctual window when range > 0.
  bool custom_attenuation = false;
  glm::dvec3 attenuation{0.0, 0.0, 1.0};
  double range = 0.0;            // 0: unbounded
  double inner_cone_angle = 0.0; // spot only, radians
  double outer_cone_angle = 0.7853981633974483;
  std::optional<double> spot_exponent;  // extras.spotExponent: Warn's model
};

struct Camera {
  enum class Projection : uint8_t { Perspective, Orthographic };
  std::string name;
  Projection projection = Projection::Perspective;
  glm::dmat4 camera_to_world{1.0};  // looks down local -Z, +Y up
  double yfov = 0.7853981633974483;
  double aspect_ratio = 0.0;        // 0: the viewport's
  double znear = 0.1;
  double zfar = 0.0;                // 0: infinite (perspective only)
  double xmag = 1.0, ymag = 1.0;    // orthographic half extents
  bool synthesized = false;         // placed by vkphong to frame the scene

  glm::dvec3 eye() const { return glm::dvec3(camera_to_world[3]); }
};

// What a primitive's indices draw: glTF modes 4-6 as triangle lists, 1-3 as
// line lists (LINE_LOOP closed, LINE_STRIP joined), 0 as points.
enum class Topology : uint8_t { Triangles, Lines, Points };
const char* to_string(Topology t);
// Indices per primitive of the topology: 3, 2 or 1.
inline size_t indices_per_primitive(Topology t) { return t == Topology::Triangles ? 3 : t == Topology::Lines ? 2 : 1; }

// A skinned primitive's vertices as the GPU skins them (glTF 2.0 "Skins"):
// the bind pose (after morph targets, in the mesh's own space) and up to
// kMaxSkinInfluences joints per vertex, indices into Scene::joint_matrices,
// weights normalised by the loader to sum to 1 (a vertex without usable
// weights: joint 0, the identity, weight 1, so it stays at its bind position).
inline constexpr int kMaxSkinInfluences = 8;
struct SkinBinding {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> tangents;  // as Primitive::tangents (w already the drawn handedness)
  std::vector<glm::uvec4> joints[2];  // influences 0-3 and 4-7
  std::vector<glm::vec4> weights[2];
};

// One glTF primitive instance, flattened into world space (counter-clockwise
// front faces); with `instances` (EXT_mesh_gpu_instancing) its vertices are in
// the mesh's own space and each instance places them. Normals are unit length
// and valid (points and lines: only when `lit`).
struct Primitive {
  std::string name;                   // e.g. "meshes[2].primitives[0]"
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> colors;      // empty: white
  std::vector<glm::vec2> texcoords[2];  // TEXCOORD_0 and _1 when the material's maps read them; empty: (0, 0)
  std::vector<glm::vec4> tangents;    // world space, w = handedness; only with a normal map

  std::vector<uint32_t> indices;      // indices_per_primitive(topology) per triangle, line or point
  Topology topology = Topology::Triangles;
  uint32_t material = 0;              // index into Scene::materials
  bool generated_normals = false;     // the file had no NORMAL
  // EXT_mesh_gpu_instancing: world = instances[i] x vertex (the node's world
  // transform x the instance's TRS), drawn as one instanced draw. Empty: one
  // instance, the vertices already in world space. Every instance of one
  // Primitive has the same handedness (the loader splits mirrored ones off,
  // their winding restored as for a mirrored node).
  std::vector<glm::dmat4> instances;
  size_t instance_count() const { return instances.empty() ? 1 : instances.size(); }
  // Skinned: what the GPU skins (the vertices above are the same pose skinned
  // on the host, for bounds, framing and the CPU reference's lighting).
  std::shared_ptr<const SkinBinding> skin;
  glm::dmat4 instance(size_t i) const { return instances.empty() ? glm::dmat4(1.0) : instances[i]; }
  size_t triangle_count() const { return topology == Topology::Triangles ? indices.size() / 3 : 0; }
  size_t element_count() const { return indices.size() / indices_per_primitive(topology); }
};

// The corners of the box around p's vertices, as placed by p.instances[i]:
// their convex hull holds every vertex of that instance in world space (eight
// points per instance, however large the mesh). For an instanced primitive.
std::vector<glm::dvec3> instance_box_corners(const Primitive& p, size_t i);

// One of the file's animations, as `info` lists it.
struct AnimationSummary {
  std::string name;
  double start = 0.0, end = 0.0;  // seconds: its earliest and latest key
  size_t channels = 0;            // usable ones
  std::string targets;            // e.g. "nodes[2] \"arm\" (rotation), nodes[5] (weights)"
};

struct Scene {
  std::string source;                  // the file it came from
  // Every file the load read: the scene file, then each external buffer and
  // image as resolved. Outputs are checked against them (never overwrite an input).
  std::vector<std::filesystem::path> source_files;
  std::vector<Primitive> primitives;
  std::vector<Material> materials;     // never empty: [0] may be the default
  std::vector<Texture> textures;       // glTF textures, by index
  // Equal and non-zero in every Scene one GltfSource poses: the textures are
  // the same, so a renderer drawing a sequence keeps them uploaded (0: unknown).
  uint64_t textures_id = 0;
  std::vector<Light> lights;
  std::vector<Camera> cameras;         // in scene-tree order
  glm::dvec3 ambient{0.0};             // Ia, scene extras.ambient
  // EXT_lights_image_based: the scene's environment light (index into the
  // file's lights, -1: none) as a map (scene/gltf_image_based_light.h).
  int environment_light = -1;
  std::shared_ptr<const EnvironmentMap> environment;
  bool default_lights = false;         // lights and ambient are vkphong's rig (scene/default_lights.h)
  std::vector<std::string> warnings;   // one line each, printed by the CLI
  std::vector<AnimationSummary> animations;  // the file's
  // The skins' joint matrices under the pose, every skin's after the other's;
  // [0] is the identity. Empty: no primitive is skinned.
  std::vector<glm::dmat4> joint_matrices;
  std::string pose;                    // what was drawn, e.g. "animations[0] \"Walk\" at t = 0.5 s"; "" without animations

  glm::dvec3 bounds_min{0.0}, bounds_max{0.0};  // of every instance
  size_t vertex_count() const;
  size_t triangle_count() const;  // drawn: each primitive's triangles times its instances
  size_t count_of(Topology t) const;  // drawn lines or points, likewise
  size_t instanced_primitive_count() const;  // primitives with EXT_mesh_gpu_instancing instances
  size_t instance_count() const;  // their instances, summed
};

// glTF's default material (baseColor 1, metallic 1, roughness 1) through the
// documented pbrMetallicRoughness mapping; used by primitives with no material.
Material default_material();

}  // namespace vkphong
