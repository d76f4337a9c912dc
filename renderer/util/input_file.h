// Reading a file someone else may have planted: opened without blocking (a
// FIFO cannot hang the open), judged by fstat on what was opened (only a
// regular file is read), and its size bounded before the first byte is read.
#pragma once

#include <sys/stat.h>

#include <cstdint>
#include <string>

#include "util/error.h"

namespace vkphong {

// Opens `path` for reading (O_NONBLOCK, then blocking again) and returns the
// descriptor of a regular file; else Error(kind) "cannot read LABEL: <why>",
// naming what it is instead (a FIFO, a directory, a device).
int open_regular_file(const std::string& path, const std::string& label, ErrorKind kind = ErrorKind::Io);
// What `mode` is, for messages: "a FIFO (named pipe)", "a directory", ...
// Inline: the glTF loader, which the fuzzer builds without util's sources, names it too.
inline const char* file_kind(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The whole of a regular file of at most `max_bytes` bytes; Error(kind) otherwise.
std::string read_regular_file(const std::string& path, const std::string& label, uint64_t max_bytes,
                              ErrorKind kind = ErrorKind::Io);

}  // namespace vkphong
