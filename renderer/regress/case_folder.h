// OUT/cases/NAME/: a folder regress owns. Whatever was left there (by an
// earlier run, or planted: a symlink out of OUT, a hard link to an input, a
// FIFO) is replaced, never followed, opened or written through.
#pragma once

#include <string>

namespace vkphong::regress {

// Makes `dir` a real directory: a symlink, FIFO or device at that name is
// removed first (a link is removed, not followed); a regular file there is an
// Error(Io) "not a directory"; its parent must exist.
void own_folder(const std::string& dir);

// Removes the working files of the case folder `dir` (new.exr, new.png,
// golden.png, heatmap.png): a link is removed, not what it names.
void clear_case_files(const std::string& dir);

// The render's log: a fresh temporary in the case folder that the child
// writes to (its stdout and stderr), renamed onto render.log when the child
// is done; never the file that was at render.log (which may be a FIFO or a
// hard link to someone's file).
class CaseLog {
 public:
  explicit CaseLog(const std::string& dir);
  ~CaseLog();  // removes the temporary if finish() was not reached
  CaseLog(const CaseLog&) = delete;
  CaseLog& operator=(const CaseLog&) = delete;
  int fd() const { return fd_; }
  // Closes the temporary and renames it onto render.log (Error(Io) if not).
  void finish();
  const std::string& path() const { return final_; }

 private:
  std::string temp_, final_;
  int fd_ = -1, slot_ = -1;
};

}  // namespace vkphong::regress
