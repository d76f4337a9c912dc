#include "util/json_input.h"

#include <algorithm>

#include "util/input_file.h"

namespace vkphong {
namespace {

// The deepest nesting of arrays and objects, brackets inside strings not
// counted; stops counting once past `limit`.
size_t nesting_depth(const std::string& text, size_t limit) {
  size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char ch : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    else if (ch == '[' || ch == '{') deepest = std::max(deepest, ++depth);
    else if ((ch == ']' || ch == '}') && depth > 0) --depth;
    if (deepest > limit) break;
  }
  return deepest;
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& label, const JsonLimits& limits,
                               ErrorKind kind) {
  if (text.size() > limits.max_bytes)
    fail(kind, label + ": " + std::to_string(text.size()) + " bytes, more than the " + std::to_string(limits.max_bytes) +
                   " accepted");
  if (nesting_depth(text, limits.max_depth) > limits.max_depth)
    fail(kind, label + ": arrays and objects nested deeper than " + std::to_string(limits.max_depth) + " levels");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string why = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, ...": the library's tag says nothing to a user.
    if (why.rfind("[json.exception.", 0) == 0 && why.find("] ") != std::string::npos) why = why.substr(why.find("] ") + 2);
    fail(kind, label + ": not valid JSON: " + why);
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& label, const JsonLimits& limits,
                              ErrorKind kind) {
  return parse_json_text(read_regular_file(path, label, limits.max_bytes, kind), label, limits, kind);
}

}  // namespace vkphong
