#include "regress/golden_confinement.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "util/error.h"

namespace vkphong::regress {

namespace fs = std::filesystem;

MadeFolders::~MadeFolders() {
  if (!kept_)
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) rmdir(it->c_str());
}

void MadeFolders::note(const std::string& dir) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path())
    missing.push_back(p.string());
  made_.insert(made_.end(), missing.rbegin(), missing.rend());
}

void make_folder(const std::string& dir, const std::string& what, MadeFolders& made) {
  made.note(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) fail(ErrorKind::Io, "cannot create " + what + " " + dir + ": " + ec.message());
  if (!fs::is_directory(dir, ec)) fail(ErrorKind::Io, "cannot create " + what + " " + dir + ": not a directory");
}

namespace {

[[noreturn]] void refuse_golden(size_t index, const Case& c, const std::string& why) {
  fail(ErrorKind::Usage, "cases[" + std::to_string(index) + "] (\"" + c.name + "\"): golden \"" + c.golden_as_written +
                             "\": " + why + "; --update writes goldens only inside the manifest's folder");
}

// The golden's path with every existing part resolved (symlinks followed);
// the rest is lexical and, being free of "..", stays below it.
fs::path resolved_golden(const fs::path& root, const fs::path& normal, size_t index, const Case& c) {
  std::error_code ec;
  fs::path existing = root / normal;
  while (existing != root && !fs::exists(fs::symlink_status(existing, ec))) existing = existing.parent_path();
  const fs::path real = fs::canonical(existing, ec);
  if (ec) refuse_golden(index, c, "cannot be resolved (" + ec.message() + ")");
  const fs::path rest = (root / normal).lexically_relative(existing);
  return rest == "." ? real : (real / rest).lexically_normal();
}

// Regress does not know which buffers and images a scene reads; whatever an
// existing golden is, it must be an EXR to be replaced (not a buffer, a
// texture, a README).
void refuse_existing_non_exr(const fs::path& resolved, size_t index, const Case& c) {
  struct stat st {};
  if (lstat(resolved.c_str(), &st) != 0) return;
  if (S_ISDIR(st.st_mode)) refuse_golden(index, c, "a folder, not a file");
  // Opened without blocking and judged by fstat: a FIFO there cannot hang the check.
  const int fd = open(resolved.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  char magic[4] = {};
  const bool regular = fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  const bool exr = regular && read(fd, magic, 4) == 4 && std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0;
  if (fd >= 0) close(fd);
  if (!regular) refuse_golden(index, c, "not a regular file");
  if (!exr) refuse_golden(index, c, "an existing file that is not an EXR image");
}

}  // namespace

void confine_golden(const Manifest& m, const Case& c, MadeFolders& made) {
  const size_t index = size_t(&c - m.cases.data());
  const fs::path written(c.golden_as_written);
  if (written.is_absolute()) refuse_golden(index, c, "an absolute path");
  const fs::path normal = written.lexically_normal();
  if (normal.empty() || *normal.begin() == "..") refuse_golden(index, c, "leaves the folder");
  if (normal == "." || !written.has_filename()) refuse_golden(index, c, "names a folder, not a file");
  std::error_code ec;
  const fs::path root = fs::canonical(m.dir, ec);
  if (ec) fail(ErrorKind::Io, "cannot resolve the manifest's folder " + m.dir + ": " + ec.message());
  const fs::path resolved = resolved_golden(root, normal, index, c);
  auto [r, q] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (r != root.end() || resolved == root) refuse_golden(index, c, "resolves to " + resolved.string() + ", outside the folder");
  refuse_existing_non_exr(resolved, index, c);
  make_folder(resolved.parent_path().string(), "the golden's folder", made);
}

void refuse_case_files_as_inputs(const Manifest& m, const std::vector<size_t>& selected, const std::string& out,
                                 const InputSet& inputs) {
  for (size_t i : selected)
    for (const char* f : {"new.exr", "new.png", "golden.png", "heatmap.png", "render.log"}) {
      const std::string file = out + "/cases/" + m.cases[i].name + "/" + f;
      if (const std::string* in = inputs.find(file))
        fail(ErrorKind::Usage, "-o " + out + ": case " + m.cases[i].name + " would write " + file + ", which is the input " +
                                   *in + "; choose another output folder");
    }
}

}  // namespace vkphong::regress
