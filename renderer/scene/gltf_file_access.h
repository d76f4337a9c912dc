// File access for the loader: which files a scene may name (its own folder and
// below, nothing else), and reading them with their size judged before the
// first byte is read. Every refusal says the true reason: missing, a FIFO, a
// directory, a path too long, permission denied, too large, too short.
#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace vkphong {

// A regular file's size, or an Error naming `label` and why it cannot be read
// (ErrorKind::Io: missing, not a regular file and what it is, permission, path too long).
uint64_t regular_file_size(const std::filesystem::path& path, const std::string& label);

// The first `bytes` bytes of a regular file whose size is already known to be
// at least that (regular_file_size); an Error naming `label` if reading fails.
std::vector<unsigned char> read_file_prefix(const std::filesystem::path& path, uint64_t bytes,
                                            const std::string& label);

// Percent-decoding (%XX) of a glTF URI (RFC 3986). '+' stays '+': it means a
// space only in HTML form data, not in a URI's path ("a+b.bin" is that file).
std::string url_decoded(const std::string& uri);

// The scene's folder: external URIs resolve inside it only. No "~" or "$VAR"
// expansion, no absolute paths, no "../" escapes, no URLs, no symlink out of it.
class SceneFolder {
 public:
  explicit SceneFolder(const std::string& base_dir);  // "" is the current directory
  // The file `uri` names, or an Error (`where`: "buffers[2].uri") saying which rule it breaks.
  std::filesystem::path resolve(const std::string& uri, const std::string& where) const;
  // How a message names the folder a URI is looked for in.
  std::string describe() const;
  // Every path resolve() returned (the files the scene reads: Scene::source_files).
  // resolve() may run on several threads at once (images are decoded in
  // parallel); read this once they are done.
  const std::vector<std::filesystem::path>& resolved() const { return resolved_; }

 private:
  std::filesystem::path root_;  // canonical
  std::string base_dir_;
  mutable std::mutex resolved_mutex_;
  mutable std::vector<std::filesystem::path> resolved_;
};

// The URI rule alone (before anything is read): absolute paths, drive letters,
// URLs, "../" escapes and NUL are refused by name.
void check_external_uri(const std::string& uri, const std::string& where);

}  // namespace vkphong
