#include "image/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include "util/error.h"

namespace vkphong {
namespace {

[[noreturn]] void fail_write(const std::string& target, const std::string& reason) {
  fail(ErrorKind::Io, "cannot write " + target + ": " + reason);
}

// Creates an empty, not yet existing temporary file beside `target` and
// returns its path. O_EXCL makes the name ours even if another process or
// thread picks the same counter, so no shared counter state is needed.
std::string reserve_temp_file(const std::string& target) {
  const size_t slash = target.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : target.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
  if (name.empty() || name == "." || name == "..") fail_write(target, "not a file name");

  const std::string prefix = dir + "." + name + ".tmp." + std::to_string(getpid()) + ".";
  for (unsigned counter = 0; counter < 1000; ++counter) {
    const std::string temp = prefix + std::to_string(counter);
    const int fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      close(fd);
      return temp;
    }
    if (errno != EEXIST) fail_write(target, std::strerror(errno));
  }
  fail_write(target, "no free temporary file name");
}

}  // namespace

void write_file_atomically(const std::string& target,
                           const std::function<void(const std::string& temp_path)>& write) {
  const std::string temp = reserve_temp_file(target);
  try {
    write(temp);
    if (std::rename(temp.c_str(), target.c_str()) != 0) fail_write(target, std::strerror(errno));
  } catch (const Error&) {
    std::remove(temp.c_str());
    throw;
  } catch (const std::exception& e) {
    std::remove(temp.c_str());
    fail_write(target, e.what());
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

void write_bytes_atomically(const std::string& target, const std::vector<unsigned char>& bytes) {
  write_file_atomically(target, [&](const std::string& temp) {
    const int fd = open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) fail_write(target, std::strerror(errno));
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int err = errno;
        close(fd);
        fail_write(target, std::strerror(err));
      }
      done += static_cast<size_t>(n);
    }
    // fsync before the rename: otherwise a crash can leave the new name
    // pointing at an empty file on some file systems.
    if (fsync(fd) != 0 && errno != EINVAL) {
      const int err = errno;
      close(fd);
      fail_write(target, std::strerror(err));
    }
    if (close(fd) != 0) fail_write(target, std::strerror(errno));
  });
}

}  // namespace vkphong
