// Output files: nothing the user owns is lost (docs/robustness.md, "Outputs").
// Every output of a run is declared first (checked before any work), written
// to a temporary beside it, and all are renamed into place together only when
// every one is written; a failure or an interrupt removes the temporaries and
// leaves every previous file as it was.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace vkphong {

// Where a path leads, to tell whether two names are one file.
struct FileIdentity {
  bool exists = false;    // then dev/ino are stat()'s, symlinks followed
  dev_t dev = 0;
  ino_t ino = 0;
  std::string resolved;   // absolute, symlinks followed; for a file not yet there,
                          // its folder's resolved path + its name; "" if the folder is missing
  bool same_file(const FileIdentity& other) const;
};
FileIdentity identify(const std::string& path);

// Files a run reads (the scene, its buffers and images, a manifest, goldens).
class InputSet {
 public:
  void add(const std::filesystem::path& path);
  void add(const std::vector<std::filesystem::path>& paths);
  // The input `path` is the same file as, or nullptr.
  const std::string* find(const std::string& path) const;

 private:
  std::vector<std::pair<std::string, FileIdentity>> inputs_;
};

// Who owns the place an output is written to.
enum class Place {
  User,   // named by the user: a symlink is written through, a FIFO or a
          // character device written to (see OutputSet::add)
  Owned,  // inside a folder vkphong owns (regress's OUT): whatever is there
          // (a symlink, a hard link, a FIFO, a device) is replaced by the
          // rename, never followed, opened or written to
};

// The outputs of one run, committed together. Thread-safe (regress stages
// goldens from its worker threads).
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();  // removes the temporaries of a set not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Declares the output `path`, named on the command line by `option` (for
  // messages, e.g. "--png"). Refuses at once, as one line:
  //   Error(Usage): an empty name; the same file as an output declared before;
  //   Error(Io): a missing folder, a directory, a block device, a socket, a
  //     symlink to a missing file.
  // A regular file (or a symlink to one: written through, the link is kept)
  // is replaced by rename; a character device or FIFO is written to directly
  // at commit (never replaced); a FIFO without a reader is refused then.
  void add(const std::string& path, const std::string& option = "", Place place = Place::User);
  // Refuses (Error(Usage)) an output that is one of `inputs`.
  void refuse_inputs(const InputSet& inputs) const;
  // Writes `bytes` for the declared output `path`: a regular file into a new
  // temporary beside it, written and flushed now (a full disk fails here); a
  // stream's bytes are kept for commit. Error(Io) on failure.
  void stage(const std::string& path, const std::vector<unsigned char>& bytes);
  // Writes the streams, then renames every temporary onto its file, all or
  // nothing: each previous file is kept under a hidden name (a hard link, else
  // renamed aside) before the first rename, so that a file that cannot be
  // replaced (a bind mount, chattr +i) is found before any is, and a rename
  // that still fails puts every replaced file back. Signals wait meanwhile.
  // Outputs never staged are left as they are.
  void commit();
  bool declared(const std::string& path) const;

 private:
  struct Output;
  Output& find(const std::string& path) const;
  void rename_all();
  std::vector<std::unique_ptr<Output>> outputs_;
  mutable std::mutex mutex_;
};

// A set of one: declare, stage and commit `target` (what write_exr, the PNG
// writers and the pipeline cache use).
void write_bytes_atomically(const std::string& target, const std::vector<unsigned char>& bytes,
                            Place place = Place::User);

}  // namespace vkphong
