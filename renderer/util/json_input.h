// JSON from files vkphong did not write (manifests, shards' results.json):
// bounded in size and nesting before it is parsed, so a small file nested
// 100,000 deep cannot exhaust the stack or the memory, and every failure is
// one line naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace vkphong {

struct JsonLimits {
  uint64_t max_bytes = 64ull << 20;  // 64 MiB
  size_t max_depth = 64;             // nested arrays and objects
};

// Parses `text`; Error(kind) "LABEL: not valid JSON: ..." or "LABEL: nested
// deeper than N levels" (checked by a scan before parsing). Strings must be
// UTF-8 (nlohmann's check).
nlohmann::json parse_json_text(const std::string& text, const std::string& label, const JsonLimits& limits,
                               ErrorKind kind);
// read_regular_file, then parse_json_text.
nlohmann::json read_json_file(const std::string& path, const std::string& label, const JsonLimits& limits,
                              ErrorKind kind);

}  // namespace vkphong
