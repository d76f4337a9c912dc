#include "scene/gltf_file_access.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <sys/stat.h>

#include "scene/gltf_messages.h"
#include "util/error.h"
#include "util/input_file.h"

namespace vkphong {
namespace fs = std::filesystem;

uint64_t regular_file_size(const fs::path& path, const std::string& label) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT) fail(ErrorKind::Io, label + ": no such file");
    if (e == ENAMETOOLONG)
      fail(ErrorKind::Io, label + ": the path (" + std::to_string(path.native().size()) +
                              " bytes) is longer than the system accepts (a component 255, the whole 4096)");
    if (e == ENOTDIR) fail(ErrorKind::Io, label + ": a component of the path is not a directory");
    fail(ErrorKind::Io, label + ": cannot read the file (" + std::strerror(e) + ")");
  }
  if (!S_ISREG(st.st_mode)) fail(ErrorKind::Io, label + ": cannot read " + file_kind(st.st_mode) + " (a regular file is needed)");
  return uint64_t(st.st_size);
}

std::vector<unsigned char> read_file_prefix(const fs::path& path, uint64_t bytes, const std::string& label) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(ErrorKind::Io, label + ": cannot read the file (" + std::strerror(errno) + ")");
  std::vector<unsigned char> out(static_cast<size_t>(bytes));
  if (bytes) f.read(reinterpret_cast<char*>(out.data()), std::streamsize(bytes));
  if (size_t(f.gcount()) != bytes)
    fail(ErrorKind::Io, label + ": cannot read the file (it ended after " + std::to_string(f.gcount()) + " bytes)");
  return out;
}

std::string url_decoded(const std::string& s) {
  auto hex = [](unsigned char c) -> unsigned char {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && s.size() > i + 2) {
      out += char((hex(static_cast<unsigned char>(s[i + 1])) << 4) | hex(static_cast<unsigned char>(s[i + 2])));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

void check_external_uri(const std::string& uri, const std::string& where) {
  const std::string path = url_decoded(uri);
  const std::string rule = ": external files must lie inside the scene's folder";
  if (path.find('\0') != std::string::npos) fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + rule);
  const bool absolute = !path.empty() && (path[0] == '/' || path[0] == '\\');
  const bool drive = path.size() >= 2 && std::isalpha(static_cast<unsigned char>(path[0])) && path[1] == ':';
  if (absolute || drive)
    fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", an absolute path" + rule);
  if (path.find("://") != std::string::npos)
    fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", a URL" + rule);
  long depth = 0;
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find_first_of("/\\", start);
    if (end == std::string::npos) end = path.size();
    const std::string part = path.substr(start, end - start);
    if (part == "..") {
      if (--depth < 0) fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + ", a \"../\" escape" + rule);
    } else if (!part.empty() && part != ".") {
      ++depth;
    }
    start = end + 1;
  }
}

SceneFolder::SceneFolder(const std::string& base_dir) : base_dir_(base_dir) {
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::absolute(base_dir.empty() ? fs::path(".") : fs::path(base_dir)), ec);
  if (ec) fail(ErrorKind::Io, "cannot resolve the scene's folder " + quoted(base_dir));
}

std::string SceneFolder::describe() const {
  return base_dir_.empty() ? "the current directory" : "the scene's folder " + quoted(base_dir_);
}

fs::path SceneFolder::resolve(const std::string& uri, const std::string& where) const {
  check_external_uri(uri, where);
  const std::string rel = url_decoded(uri);
  std::error_code ec;
  fs::path p = fs::weakly_canonical(root_ / fs::path(rel), ec);
  if (ec) p = root_ / fs::path(rel);  // let the read say why (too long, not a directory)
  auto [r, q] = std::mismatch(root_.begin(), root_.end(), p.begin(), p.end());
  if (r != root_.end())
    fail(ErrorKind::Input, where + ": refusing " + quoted(uri) + " (a symlink out of the folder): external files "
                                   "must lie inside the scene's folder");
  {
    const std::lock_guard<std::mutex> lock(resolved_mutex_);  // the image decoders resolve in parallel
    resolved_.push_back(p);
  }
  return p;
}

}  // namespace vkphong
