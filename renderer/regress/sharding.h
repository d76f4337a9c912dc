// Which shard of a regress run this process is, the way CI systems say it:
// --shard I/N, else Bazel's TEST_SHARD_INDEX/TEST_TOTAL_SHARDS, GitLab's
// CI_NODE_INDEX/CI_NODE_TOTAL (1-based), CircleCI's
// CIRCLE_NODE_INDEX/CIRCLE_NODE_TOTAL, else the one shard 0/1. A malformed or
// out-of-range value is a usage error naming the variable.
#pragma once

#include <cstdlib>
#include <functional>
#include <optional>
#include <string>

namespace vkphong::regress {

struct Shard {
  int index = 0;  // 0-based, < count
  int count = 1;
  std::string source;  // where it came from, e.g. "CI_NODE_INDEX/CI_NODE_TOTAL (GitLab)"; empty: the default
};

using Environment = std::function<const char*(const char*)>;
inline const char* process_environment(const char* name) { return std::getenv(name); }

Shard resolve_shard(const std::optional<std::string>& flag, const Environment& env = process_environment);

// Bazel asks a test runner that shards to say so by touching $TEST_SHARD_STATUS_FILE.
void touch_shard_status_file(const Environment& env = process_environment);

}  // namespace vkphong::regress
