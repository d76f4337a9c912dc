#include "cli/diagnostics.h"

#include <cstdio>
#include <mutex>
#include <vector>

namespace vkphong::cli {
namespace {

std::mutex g_mutex;
std::vector<std::string> g_lines;

void hold(const char* kind, const std::string& text) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_lines.push_back(std::string("vkphong: ") + kind + ": " + text);
}

}  // namespace

void note(const std::string& text) { hold("note", text); }
void warning(const std::string& text) { hold("warning", text); }

void print_diagnostics() {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const auto& line : g_lines) std::fprintf(stderr, "%s\n", line.c_str());
  g_lines.clear();
}

}  // namespace vkphong::cli
