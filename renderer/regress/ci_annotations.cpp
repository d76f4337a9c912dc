#include "regress/ci_annotations.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "util/utf8.h"

namespace vkphong::regress {

namespace {

std::string replace_all(std::string s, char from, const char* to) {
  std::string out;
  for (char c : s) {
    if (c == from) out += to;
    else out += c;
  }
  return out;
}

// A table cell: one line, no column break, no HTML (the summary renders it).
std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '|': out += "\\|"; break;
      case '\n': case '\r': out += ' '; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '`': out += "\\`"; break;
      default: out += c;
    }
  }
  return out;
}

bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v && std::strcmp(v, value) == 0;
}

// Appends `text` to `path` in one write, never truncating what earlier steps wrote.
bool append_file(const std::string& path, const std::string& text, std::string& why) {
  const int fd = open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC | O_NOCTTY | O_NONBLOCK, 0644);
  if (fd < 0) {
    why = std::strerror(errno);
    return false;
  }
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      why = n < 0 ? std::strerror(errno) : "short write";
      close(fd);
      return false;
    }
    done += size_t(n);
  }
  if (close(fd) != 0) {
    why = std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace

std::string github_escape_data(const std::string& s) {
  return replace_all(replace_all(replace_all(s, '%', "%25"), '\r', "%0D"), '\n', "%0A");
}

std::string github_escape_property(const std::string& s) {
  return replace_all(replace_all(github_escape_data(s), ':', "%3A"), ',', "%2C");
}

std::string annotation_file(const CaseResult& r, const std::string& manifest_path) {
  return r.c->uses_assets ? manifest_path : r.c->scene;
}

std::string github_annotations(const std::vector<CaseResult>& results, const std::string& manifest_path) {
  std::string out;
  for (const auto& r : results) {
    if (!is_failure(r.outcome)) continue;
    const std::string title = "vkphong regress: " + r.c->name + " " + to_string(r.outcome);
    out += "::error file=" + github_escape_property(annotation_file(r, manifest_path)) +
           ",title=" + github_escape_property(title) + "::" + github_escape_data(r.message) + "\n";
  }
  return out;
}

std::string github_step_summary(const std::string& title, const std::vector<CaseResult>& results) {
  size_t failing = 0;
  for (const auto& r : results) failing += is_failure(r.outcome) ? 1 : 0;
  std::string md = "\n### " + markdown_cell(title) + "\n\n" + std::to_string(failing) + " of " +
                   std::to_string(results.size()) + " cases failing.\n\n";
  if (failing == 0) return md;
  md += "| case | outcome | figures |\n| --- | --- | --- |\n";
  for (const auto& r : results)
    if (is_failure(r.outcome))
      md += "| " + markdown_cell(r.c->name) + " | " + to_string(r.outcome) + " | " + markdown_cell(r.message) + " |\n";
  return md + "\n";
}

void report_to_ci(const std::string& title, const std::vector<CaseResult>& results, const std::string& manifest_path) {
  if (!env_is("GITHUB_ACTIONS", "true")) return;
  std::fputs(github_annotations(results, manifest_path).c_str(), stdout);
  std::fflush(stdout);
  const char* summary = std::getenv("GITHUB_STEP_SUMMARY");
  if (!summary || !*summary) {
    std::fprintf(stderr, "vkphong: warning: GITHUB_STEP_SUMMARY is not set: no job summary written\n");
    return;
  }
  std::string why;
  if (!append_file(summary, github_step_summary(title, results), why))
    std::fprintf(stderr, "vkphong: warning: cannot append the job summary to %s: %s\n",
                 terminal_text(summary).c_str(), why.c_str());
}

}  // namespace vkphong::regress
