// A regression manifest (JSON, format in docs/regression.md): the cases that
// `vkphong regress` renders and compares with their goldens.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"
#include "regress/device_goldens.h"
#include "regress/flip_thresholds.h"
#include "regress/masks.h"
#include "regress/percentile_check.h"

namespace vkphong::regress {

struct Case {
  std::string name;            // unique, [A-Za-z0-9._-]+: names the output folder and the JUnit test
  std::string scene;           // the scene path, resolved (relative to the manifest's folder)
  std::string scene_as_written;
  bool uses_assets = false;    // the scene path starts with ${assets} or ${assets_next}
  std::string shading;         // a shading model's name (shading_model_names()) | "" (the materials' own)
  std::string specular;        // phong | blinn | "" (the materials' own)
  std::string size;            // WxH
  std::string precision;       // fp16 | fp32 | fp64 (render --precision) | "" (not passed: the renderer's default)
  bool half = false;           // render --half: 16-bit EXR channels (the golden is stored the same way)
  std::string time;            // render --time (seconds, as written) | "" (not passed: t = 0)
  std::string animation;       // render --animation | "" (not passed: the file's first)
  std::vector<std::string> options;  // more `vkphong render` options, passed through as they are
                                     // (never an output option: regress chooses a case's files)
  double timeout_seconds = 300;      // the render is killed and the case an error after this long
  std::string golden;          // resolved path of the golden EXR (after choose_goldens: this device's)
  std::string golden_as_written;
  GoldenChoice golden_choice;  // which golden, for which device, why (golden_lookup.h choose_goldens)
  CompareThresholds thresholds;
  std::optional<FlipCheck> flip;      // "flip": FLIP against the golden decides the verdict
  std::vector<std::string> channels;  // empty: all
  std::optional<PercentileCheck> percentile;  // "percentile": p-th percentile of the error decides
  MaskSpec mask;                      // "mask": pixels not compared (regress/masks.h)
};

struct Manifest {
  std::string path;
  std::string dir;         // the manifest's folder: relative paths start here
  std::string assets_dir;       // ${assets}: $VKPHONG_ASSETS, else the manifest's "assets" (relative to dir)
  std::string assets_next_dir;  // ${assets_next}: $VKPHONG_ASSETS_NEXT, else "assets_next" (files that
                                // need newer support, e.g. Draco: kept apart from the assets)
  std::string golden_device;    // "golden_device": the driver the plain goldens were rendered on; "" undeclared
  std::vector<Case> cases;
};

// Parses and checks the whole manifest. Throws Error(Input) naming the file
// and the key, e.g. "m.json: cases[2].thresholds.fail: expected a number >= 0".
Manifest load_manifest(const std::string& path);

// The indices of the cases in shard `index` of `count` (0 <= index < count):
// case i belongs to shard i mod count, in manifest order.
std::vector<size_t> shard_cases(size_t case_count, int index, int count);

}  // namespace vkphong::regress
