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

std::vector<std::string> unused_goldens(const Manifest& m) {
  std::set<fs::path> used, folders;
  std::error_code ec;
  for (const Case& c : m.cases) {
    const fs::path g = fs::path(c.golden).lexically_normal();
    used.insert(g);
    folders.insert(g.parent_path());
  }
  std::vector<std::string> unused;
  for (const fs::path& dir : folders) {
    for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path p = (dir / it->path().filename()).lexically_normal();
      if (p.extension() != ".exr" || !it->is_regular_file(ec) || used.count(p)) continue;
      unused.push_back(p.string());
    }
  }
  std::sort(unused.begin(), unused.end());
  return unused;
}

}  // namespace vkphong::regress
