#include "util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace vkphong {

int open_regular_file(const std::string& path, const std::string& label, ErrorKind kind) {
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(errno == ENOENT ? kind : ErrorKind::Io, "cannot read " + label + ": " + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int err = errno;
    close(fd);
    fail(ErrorKind::Io, "cannot read " + label + ": " + std::strerror(err));
  }
  if (!S_ISREG(st.st_mode)) {
    close(fd);
    fail(kind, "cannot read " + label + ": it is " + file_kind(st.st_mode) + " (a regular file is needed)");
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

std::string read_regular_file(const std::string& path, const std::string& label, uint64_t max_bytes, ErrorKind kind) {
  const int fd = open_regular_file(path, label, kind);
  struct stat st {};
  fstat(fd, &st);
  if (uint64_t(st.st_size) > max_bytes) {
    close(fd);
    fail(kind, "cannot read " + label + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                   std::to_string(max_bytes) + " accepted");
  }
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      close(fd);
      fail(ErrorKind::Io, "cannot read " + label + ": " + std::strerror(err));
    }
    if (n == 0) break;
    out.append(buf, size_t(n));
    if (out.size() > max_bytes) {  // it grew while we read
      close(fd);
      fail(kind, "cannot read " + label + ": more than the " + std::to_string(max_bytes) + " bytes accepted");
    }
  }
  close(fd);
  return out;
}

}  // namespace vkphong
