// Every loader bug found so far (tests/fuzz/crashes/, written by
// tests/fuzz/make_corpus.py; add each new fuzzer finding there) is loaded again
// and must be rejected with a vkphong::Error; the seed corpus (tests/fuzz/corpus/)
// must load or be rejected the same way. A crash, a sanitizer report or any
// other exception fails. The loader runs as under the fuzzer: from memory, with
// the fuzzer's limits, external URIs resolving in a folder holding buffer.bin.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_options.h"
#include "gltf_writer.h"
#include "scene/gltf_loader.h"
#include "util/error.h"

namespace vkphong {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const std::string& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<unsigned char> bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The fuzzer's folder for external URIs: one 44-byte triangle buffer.
std::string base_dir() {
  static const std::string dir = [] {
    std::string d = test::make_temp_dir("replay");
    std::ofstream f(d + "/buffer.bin", std::ios::binary);
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t idx[4] = {0, 1, 2, 0};
    f.write(reinterpret_cast<const char*>(pos), sizeof pos);
    f.write(reinterpret_cast<const char*>(idx), sizeof idx);
    return d;
  }();
  return dir;
}

// "error", "loaded", or a failure description.
std::string outcome(const fs::path& p) {
  try {
    load_gltf_from_memory(bytes_of(p), p.filename().string(), base_dir(), fuzz::options());
    return "loaded";
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos) return "error spanning lines: " + what.substr(0, 200);
    return "error";
  } catch (const std::exception& e) {
    return std::string("a non-vkphong exception: ") + e.what();
  }
}

const std::string kFuzzDir = std::string(VKPHONG_SOURCE_DIR) + "/tests/fuzz";

TEST(FuzzCrashReplay, EveryCrashIsRejectedCleanly) {
  const auto crashes = files_in(kFuzzDir + "/crashes");
  // A missing or emptied folder would make this loop run zero times and pass.
  ASSERT_GE(crashes.size(), 4u) << kFuzzDir << "/crashes holds fewer than the 4 known reproducers: "
                                << "rerun tests/fuzz/make_corpus.py";
  for (const fs::path& p : crashes) EXPECT_EQ(outcome(p), "error") << p;
  RecordProperty("crash_inputs", int(crashes.size()));
}

TEST(FuzzCrashReplay, SeedCorpusLoadsOrIsRejectedCleanly) {
  const auto seeds = files_in(kFuzzDir + "/corpus");
  EXPECT_GE(seeds.size(), 5u);
  size_t loaded = 0;
  for (const fs::path& p : seeds) {
    const std::string o = outcome(p);
    EXPECT_TRUE(o == "loaded" || o == "error") << p << ": " << o;
    loaded += o == "loaded";
  }
  // The hand-made seeds are valid files: they reach the loader's far end.
  EXPECT_EQ(loaded, seeds.size());
}

}  // namespace
}  // namespace vkphong
