#include "bench/scene_variants.h"

#include <chrono>
#include <cstdio>

#include "bench/procedural.h"
#include "bench/time_stats.h"
#include "scene/gltf_loader.h"
#include "util/error.h"
#include "util/parse.h"

namespace vkphong::bench {
namespace {

// A file posed as o asks, with the median host time of kPoseSamples poses when
// it animates, skins or morphs anything (else 0).
SceneVariant posed_file(const std::string& path, const BenchOptions& o) {
  LoadOptions load;
  load.animation = o.animation;
  load.time = o.time;
  const GltfSource source(path, load);
  SceneVariant v;
  v.label = path;
  v.from_file = true;
  std::vector<double> ms;
  constexpr int kPoseSamples = 5;
  for (int i = 0; i < kPoseSamples; ++i) {
    const auto start = std::chrono::steady_clock::now();
    v.scene = source.scene_at(o.animation, o.time);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (v.scene.pose.empty()) break;
  }
  if (!v.scene.pose.empty()) v.pose_ms = summarize(ms).median;
  return v;
}

}  // namespace

std::vector<SceneVariant> variants_of(const std::string& spec_text, const BenchOptions& o) {
  ProceduralSpec spec;
  spec.lights = o.lights;
  const bool procedural = parse_procedural(spec_text, spec);
  const std::string& sweep = o.sweep.name;
  if (!procedural && (sweep == "tessellation" || sweep == "lights" || sweep == "samples"))
    fail(ErrorKind::Usage, "--sweep " + sweep + " needs procedural scenes (sphere[:T] or torus[:T]), not " + spec_text);
  std::vector<SceneVariant> out;
  auto make = [&](const ProceduralSpec& s, int w, int h, const std::string& value) {
    SceneVariant v;
    if (procedural) {
      v.scene = make_procedural_scene(s);
      v.label = describe(s);
      v.exact_sphere = s.shape == Shape::Sphere;
    } else {
      v = posed_file(spec_text, o);
    }
    v.width = w;
    v.height = h;
    v.sweep_value = value;
    return v;
  };
  if (sweep.empty()) {
    out.push_back(make(spec, o.width, o.height, ""));
    return out;
  }
  for (const std::string& value : o.sweep.values) {
    ProceduralSpec s = spec;
    int w = o.width, h = o.height;
    if (sweep == "size") {
      if (std::sscanf(value.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        fail(ErrorKind::Usage, "--sweep size=" + value + ": expected WxH");
    } else {
      const double x = parse_real(value).value_or(0.0);
      if (!(x >= 1 && x <= 1e8)) fail(ErrorKind::Usage, "--sweep " + sweep + ": bad value \"" + value + "\"");
      if (sweep == "tessellation") s.triangles = size_t(x);
      else if (sweep == "lights") {
        if (x > 256) fail(ErrorKind::Usage, "--sweep lights: at most 256");
        s.lights = int(x);
      } else if (sweep == "samples") s.samples = int(x);
      else fail(ErrorKind::Usage, "--sweep " + sweep + ": expected tessellation, lights, size or samples");
    }
    SceneVariant v = make(s, w, h, value);
    if (sweep == "tessellation") v.sweep_value = std::to_string(v.scene.triangle_count());
    if (sweep == "samples") v.sweep_value = std::to_string(v.scene.lights.size());
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace vkphong::bench
