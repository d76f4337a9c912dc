// vkphong's entry point: dispatch to a subcommand and turn every error into one
// line "vkphong: error: ..." with exit status 1 (2 for usage errors).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "util/error.h"

namespace {

const char* const kHelp =
    "usage: vkphong COMMAND [options]\n"
    "\n"
    "Renders glTF scenes with the Phong illumination model on Vulkan (lavapipe),\n"
    "headless, to OpenEXR.\n"
    "\n"
    "commands:\n"
    "  render    render a scene to an EXR image (vkphong render --help)\n"
    "  diff      compare two EXR images as idiff does (vkphong diff --help)\n"
    "  regress   render a manifest's cases and compare them with goldens\n"
    "            (vkphong regress --help)\n"
    "  info      what a scene requires and the pipelines a render builds\n"
    "            (vkphong info --help)\n"
    "  bench     measure flat, Gouraud and Phong: time, exact counts, error\n"
    "            (vkphong bench --help)\n"
    "\n"
    "  vkphong --help | --version\n";

// Lavapipe's attachments and bins are large fresh allocations; in 4 KiB pages
// their first touch costs more page faults than the frame costs rendering
// (measured in docs/performance.md: 39k -> 12k faults, 0.36 -> 0.28 s for the
// default scene). glibc reads GLIBC_TUNABLES only at start-up, so a command
// that renders sets glibc.malloc.hugetlb=1 (transparent huge pages for large
// allocations) and re-executes itself once. VKPHONG_NO_REEXEC=1 turns it off.
void reexec_with_huge_pages(char** argv) {
  if (std::getenv("VKPHONG_NO_REEXEC")) return;
  const char* current = std::getenv("GLIBC_TUNABLES");
  std::string tunables = current ? current : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  execv("/proc/self/exe", argv);
  // Not re-executed (no /proc, say): carry on with ordinary pages.
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      std::fputs(kHelp, stderr);
      return 2;
    }
    const std::string command = args[0];
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (command == "-h" || command == "--help" || command == "help") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (command == "--version") {
      std::printf("vkphong %s\n", VKPHONG_VERSION);
      return 0;
    }
    if (command == "render") {
      reexec_with_huge_pages(argv);
      return vkphong::cli::render_command(rest);
    }
    if (command == "diff") return vkphong::cli::diff_command(rest);
    if (command == "info") return vkphong::cli::info_command(rest);
    if (command == "regress") return vkphong::cli::regress_command(rest);
    if (command == "bench") {
      reexec_with_huge_pages(argv);
      return vkphong::cli::bench_command(rest);
    }
    throw vkphong::Error(vkphong::ErrorKind::Usage, "unknown command \"" + command + "\" (see vkphong --help)");
  } catch (const vkphong::Error& e) {
    std::fprintf(stderr, "vkphong: error: %s\n", one_line(e.what()).c_str());
    return e.kind() == vkphong::ErrorKind::Usage ? 2 : 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "vkphong: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkphong: error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
}
