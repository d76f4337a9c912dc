// Text from file names and messages that may not be UTF-8 (a folder "caf\xe9/",
// a Latin-1 error from a library): JSON and XML need UTF-8, so such bytes are
// written as the four characters \xHH instead of failing the whole run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace vkphong {

// The length of the valid UTF-8 sequence at s[i] (1-4), or 0 if there is none
// (a stray byte, an overlong form, a surrogate, past U+10FFFF).
size_t utf8_sequence_length(const std::string& s, size_t i);
// The code point of the valid sequence at s[i] of length `n`.
unsigned utf8_code_point(const std::string& s, size_t i, size_t n);
// `s` with every byte that is not part of valid UTF-8 written as "\xHH".
std::string utf8_or_escaped(const std::string& s);
// For a terminal: control characters (ESC, BEL, ... and DEL) as "\xHH", so a
// name from a file cannot move the cursor or recolour the screen; tab kept.
std::string terminal_text(const std::string& s);
// The same for every string (and key) in `j`, recursively.
nlohmann::json utf8_json(const nlohmann::json& j);

}  // namespace vkphong
