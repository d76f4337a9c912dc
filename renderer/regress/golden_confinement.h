// What a regress run may write, checked before any case runs: --update's
// goldens stay inside the manifest's folder, and the files a case writes in
// OUT/cases/NAME/ are never inputs. The folders a run creates before its first
// case are removed again when it is refused (MadeFolders).
#pragma once

#include <string>
#include <vector>

#include "image/atomic_file.h"
#include "regress/manifest.h"

namespace vkphong::regress {

// The folders a run created before it started any case: removed again
// (those still empty, deepest first) unless keep() was called.
class MadeFolders {
 public:
  MadeFolders() = default;
  MadeFolders(const MadeFolders&) = delete;
  MadeFolders& operator=(const MadeFolders&) = delete;
  ~MadeFolders();
  // Before `dir` is created: notes each level of it that does not exist yet.
  void note(const std::string& dir);
  void keep() { kept_ = true; }

 private:
  std::vector<std::string> made_;
  bool kept_ = false;
};

// create_directories, with the reason in one line when it fails.
void make_folder(const std::string& dir, const std::string& what, MadeFolders& made);

// --update writes c's golden (c.golden_as_written, this device's): it must lie
// inside the manifest's folder by its resolved path (no absolute path, no
// "../", no symlink out), and an existing file there must be an EXR. Creates
// the folders it needs (inside). Error(Usage) naming the case otherwise.
void confine_golden(const Manifest& m, const Case& c, MadeFolders& made);

// Error(Usage) when a file a selected case writes in OUT/cases/NAME/ is one of `inputs`.
void refuse_case_files_as_inputs(const Manifest& m, const std::vector<size_t>& selected, const std::string& out,
                                 const InputSet& inputs);

}  // namespace vkphong::regress
