// Files are replaced atomically so that a crash, a full disk or a failed
// encoder never leaves a truncated image where a previous good one was.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace vkphong {

// Reserves a temporary file beside `target` (same directory, so the final
// rename cannot cross file systems), named ".<target name>.tmp.<pid>.<n>",
// calls `write(temp_path)` to fill it, then renames it over `target`.
// On any failure (the callback throws, the rename fails) the temporary is
// removed, `target` is left as it was and an exception propagates:
// vkphong::Error as thrown by the callback, any other std::exception from the
// callback wrapped as Error(ErrorKind::Io, "cannot write <target>: ...").
// The new file gets the default mode (0666 & ~umask), not the old file's mode;
// a symlink at `target` is replaced, not written through.
void write_file_atomically(const std::string& target,
                           const std::function<void(const std::string& temp_path)>& write);

// write_file_atomically with a callback that writes `bytes`, checking every
// write and flushing them to disk before the rename.
void write_bytes_atomically(const std::string& target, const std::vector<unsigned char>& bytes);

}  // namespace vkphong
