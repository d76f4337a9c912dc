// libFuzzer target over the glTF loader: any byte string is handed to
// load_gltf_from_memory, as a .gltf or a .glb (the loader looks at the magic).
// A vkphong::Error is the expected answer to bad input; a crash, a sanitizer
// report, any other exception, a hang (-timeout) or a memory blow-up
// (-rss_limit_mb) is a finding. See docs/robustness.md and tools/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "fuzz_options.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace {

std::string g_base_dir;

}  // namespace

// External URIs resolve in a private folder holding one 44-byte buffer
// (buffer.bin: a triangle, as the seeds use), so the external-file paths run too.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  char pattern[] = "/tmp/vkphong-fuzz-XXXXXX";
  if (!mkdtemp(pattern)) std::abort();
  g_base_dir = pattern;
  std::ofstream f(g_base_dir + "/buffer.bin", std::ios::binary);
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const uint16_t idx[4] = {0, 1, 2, 0};
  f.write(reinterpret_cast<const char*>(pos), sizeof pos);
  f.write(reinterpret_cast<const char*>(idx), sizeof idx);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  try {
    vkphong::load_gltf_from_memory(bytes, "fuzz.gltf", g_base_dir, vkphong::fuzz::options());
  } catch (const vkphong::Error&) {
  }
  return 0;
}
