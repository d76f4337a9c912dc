#include "regress/sharding.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "util/error.h"
#include "util/input_file.h"

namespace vkphong::regress {
namespace {

int parse_count(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') fail(ErrorKind::Usage, what + " " + s + ": expected an integer");
  if (v < 0 || v > 1000000) fail(ErrorKind::Usage, what + " " + s + ": expected 0 to 1000000");
  return int(v);
}

Shard checked(int index, int count, const std::string& source) {
  if (count < 1 || index < 0 || index >= count)
    fail(ErrorKind::Usage, source + ": shard " + std::to_string(index) + " of " + std::to_string(count) +
                               ": expected 0 <= index < count");
  return {index, count, source};
}

struct Protocol {
  const char* index_var;
  const char* count_var;
  int first;  // the first shard's index: 0, or 1 for GitLab
  const char* ci;
};
const Protocol kProtocols[] = {
    {"TEST_SHARD_INDEX", "TEST_TOTAL_SHARDS", 0, "Bazel"},
    {"CI_NODE_INDEX", "CI_NODE_TOTAL", 1, "GitLab"},
    {"CIRCLE_NODE_INDEX", "CIRCLE_NODE_TOTAL", 0, "CircleCI"},
};

}  // namespace

Shard resolve_shard(const std::optional<std::string>& flag, const Environment& env) {
  if (flag) {
    const auto slash = flag->find('/');
    if (slash == std::string::npos) fail(ErrorKind::Usage, "--shard " + *flag + ": expected I/N, e.g. 0/4");
    return checked(parse_count(flag->substr(0, slash), "--shard"), parse_count(flag->substr(slash + 1), "--shard"),
                   "--shard");
  }
  for (const Protocol& p : kProtocols) {
    // Both must be set: GitLab sets CI_NODE_TOTAL=1 in every job but
    // CI_NODE_INDEX only in `parallel:` jobs.
    const char* i = env(p.index_var);
    const char* n = env(p.count_var);
    if (!i || !n || !*i || !*n) continue;
    const std::string source = std::string(p.index_var) + "/" + p.count_var + " (" + p.ci + ")";
    const int index = parse_count(i, p.index_var), count = parse_count(n, p.count_var);
    if (p.first == 1 && index == 0) fail(ErrorKind::Usage, source + ": " + p.index_var + " is 1-based, got 0");
    return checked(index - p.first, count, source);
  }
  return {};
}

void touch_shard_status_file(const Environment& env) {
  const char* status = env("TEST_SHARD_STATUS_FILE");
  if (!status || !*status) return;
  // Without blocking (a FIFO with no reader is ENXIO, not a hang), and only a regular file.
  const int fd = open(status, O_WRONLY | O_CREAT | O_APPEND | O_NONBLOCK | O_NOCTTY | O_CLOEXEC, 0644);
  if (fd < 0) fail(ErrorKind::Io, std::string("cannot touch TEST_SHARD_STATUS_FILE ") + status + ": " + std::strerror(errno));
  struct stat st {};
  const bool regular = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  close(fd);
  if (!regular)
    fail(ErrorKind::Io, std::string("cannot touch TEST_SHARD_STATUS_FILE ") + status + ": it is " + file_kind(st.st_mode) +
                            " (a regular file is needed)");
}

}  // namespace vkphong::regress
