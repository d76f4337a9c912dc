#include "regress/case_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "util/error.h"
#include "util/interrupts.h"

namespace vkphong::regress {
namespace fs = std::filesystem;

void own_folder(const std::string& dir) {
  struct stat st {};
  if (lstat(dir.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return;
    // A regular file may be someone's data: refused. A symlink, a FIFO, a
    // device or a socket is not a folder's content: the name goes, not its target.
    if (S_ISREG(st.st_mode)) fail(ErrorKind::Io, "cannot create " + dir + ": a file is in the way (not a directory)");
    std::error_code ec;
    fs::remove(dir, ec);
    if (ec) fail(ErrorKind::Io, "cannot replace " + dir + " with a folder: " + ec.message());
  } else if (errno != ENOENT) {
    fail(ErrorKind::Io, "cannot create " + dir + ": " + std::strerror(errno));
  }
  if (mkdir(dir.c_str(), 0777) != 0) fail(ErrorKind::Io, "cannot create " + dir + ": " + std::strerror(errno));
}

void clear_case_files(const std::string& dir) {
  for (const char* name : {"new.exr", "new.png", "golden.png", "heatmap.png"}) {
    const fs::path p = fs::path(dir) / name;
    std::error_code ec;
    fs::remove_all(p, ec);  // never follows a symlink; a planted folder inside OUT goes too
    if (ec) fail(ErrorKind::Io, "cannot remove the old " + p.string() + ": " + ec.message());
  }
}

CaseLog::CaseLog(const std::string& dir) : final_((fs::path(dir) / "render.log").string()) {
  const std::string prefix = (fs::path(dir) / (".render.log.tmp." + std::to_string(getpid()) + ".")).string();
  const interrupts::Creating creating;  // registered before a signal's last sweep
  for (unsigned counter = 0; counter < 1000 && fd_ < 0; ++counter) {
    temp_ = prefix + std::to_string(counter);
    fd_ = open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno != EEXIST) fail(ErrorKind::Io, "cannot write " + final_ + ": " + std::strerror(errno));
  }
  if (fd_ < 0) fail(ErrorKind::Io, "cannot write " + final_ + ": no free temporary file name");
  slot_ = interrupts::add_temporary(temp_);
}

CaseLog::~CaseLog() {
  if (fd_ >= 0) close(fd_);
  if (!temp_.empty()) unlink(temp_.c_str());
  interrupts::remove_temporary(slot_);
}

void CaseLog::finish() {
  if (fd_ >= 0 && close(fd_) != 0) fail(ErrorKind::Io, "cannot write " + final_ + ": " + std::strerror(errno));
  fd_ = -1;
  if (std::rename(temp_.c_str(), final_.c_str()) != 0)
    fail(ErrorKind::Io, "cannot write " + final_ + ": " + std::strerror(errno));
  interrupts::remove_temporary(slot_);
  slot_ = -1;
  temp_.clear();
}

}  // namespace vkphong::regress
