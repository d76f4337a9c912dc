// A number that is the whole of a piece of user text (a flag's value, a sweep
// value, an environment variable), or nothing: empty text, trailing characters
// or an overflow. The caller checks the range and words its own error.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <optional>
#include <string>

namespace vkphong {

inline std::optional<long long> parse_integer(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno) return std::nullopt;
  return n;
}

// strtod's syntax: also "1e3", "inf" and "nan", which callers refuse as they need.
inline std::optional<double> parse_real(const std::string& text) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0') return std::nullopt;
  return d;
}

}  // namespace vkphong
