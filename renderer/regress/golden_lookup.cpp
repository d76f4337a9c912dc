#include "regress/golden_lookup.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

namespace vkphong::regress {

namespace fs = std::filesystem;

bool in_ci() {
  const char* v = std::getenv("CI");
  return v && (std::strcmp(v, "true") == 0 || std::strcmp(v, "1") == 0);
}

namespace {

bool file_exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// The manifest's own golden of `c`, before or after choose_goldens.
const std::string& plain_golden(const Case& c) { return c.golden_choice.plain.empty() ? c.golden : c.golden_choice.plain; }

}  // namespace

void choose_goldens(Manifest& m, const DeviceKey& device) {
  for (Case& c : m.cases) {
    const ChosenGolden chosen = choose_golden(plain_golden(c), c.golden_choice.plain.empty() ? c.golden_as_written
                                                                                             : c.golden_choice.plain_as_written,
                                              device, m.golden_device, &file_exists);
    c.golden = chosen.path;
    c.golden_as_written = chosen.as_written;
    c.golden_choice = chosen.choice;
  }
}

std::vector<std::string> unused_goldens(const Manifest& m) {
  std::set<fs::path> used, folders;
  std::error_code ec;
  for (const Case& c : m.cases) {
    const fs::path g = fs::path(plain_golden(c)).lexically_normal();
    used.insert(g);
    folders.insert(g.parent_path());
  }
  std::vector<std::string> unused;
  for (const fs::path& dir : folders) {
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path p = (dir / it->path().filename()).lexically_normal();
      if (p.extension() != ".exr" || !it->is_regular_file(ec) || used.count(p)) continue;
      bool per_device = false;
      for (const Case& c : m.cases) per_device = per_device || is_device_golden_of(p.string(), plain_golden(c));
      if (per_device) continue;
      unused.push_back(p.string());
    }
  }
  std::sort(unused.begin(), unused.end());
  return unused;
}

}  // namespace vkphong::regress
