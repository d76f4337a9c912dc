// The scenes a bench scene argument stands for: one per sweep point (--sweep
// NAME=V1,V2,...), or the scene alone; the sweep's values are checked here
// (ErrorKind::Usage).
#pragma once

#include <string>
#include <vector>

#include "bench/runner.h"
#include "scene/scene.h"

namespace vkphong::bench {

// One scene as the bench draws it: a file posed (once) or a procedural scene
// built, at one sweep point.
struct SceneVariant {
  std::string label;  // the file, or describe(ProceduralSpec)
  Scene scene;
  double pose_ms = 0;  // host time to pose a glTF file (pose_of)
  bool exact_sphere = false;
  bool from_file = false;     // a glTF file (else procedural)
  bool vertex_cache = false;  // its triangles reordered (bench/vertex_order.h)
  int width = 0, height = 0;
  std::string sweep_value;
};

// `spec_text`: a glTF file or a procedural "sphere[:T]"/"torus[:T]".
std::vector<SceneVariant> variants_of(const std::string& spec_text, const BenchOptions& o);

}  // namespace vkphong::bench
