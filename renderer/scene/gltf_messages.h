// How the loader's messages quote what a file contains: one line, bounded,
// printable. A file's bytes reach stderr only through these.
#pragma once

#include <string>

namespace vkphong {

// Error details (everything after "file: ") are one line of at most this many
// characters: a data: URI quoted whole would otherwise make a megabyte line.
inline constexpr size_t kMaxDetail = 300;

// Control bytes and bytes that are not valid UTF-8 become "\xNN"; the rest is kept.
std::string printable(const std::string& s);

// `msg` on one line (newlines and tabs as spaces), cut at kMaxDetail with "...".
std::string one_line(std::string msg);

// A user string quoted in a message: printable, cut at 80 characters.
std::string quoted(const std::string& s);

}  // namespace vkphong
