// vkphong's entry point: dispatch to a subcommand and turn every error into one
// line "vkphong: error: ..." with exit status 1 (2 for usage errors).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/completion.h"
#include "cli/diagnostics.h"
#include "cli/version.h"
#include "util/error.h"
#include "util/interrupts.h"
#include "util/utf8.h"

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
    "  bench     measure the shading models: time, exact counts, error\n"
    "            (vkphong bench --help)\n"
    "\n"
    "  vkphong --help | --version\n";

// Lavapipe's attachments, bins and per-draw vertex buffers are large
// allocations, made afresh every frame; in 4 KiB pages their first touch costs
// more page faults than rendering (docs/performance.md). glibc reads
// GLIBC_TUNABLES only at start-up, so a command that renders sets, where the
// user has not, and re-executes itself once:
//   hugetlb=1: transparent huge pages for large allocations (39k -> 12k faults
//     for the default scene's render);
//   mmap_threshold=32 MiB (glibc's maximum), trim_threshold=1 GiB, top_pad=64 MiB:
//     freed blocks stay in the heap for the next frame instead of being unmapped
//     and faulted in again (bench, glmark2's cat: ~800 -> ~0 faults per frame,
//     21.7 -> 9.8 ms per frame).
// mmap_threshold and top_pad only for a command that draws frames in a loop
// (`frame_loop`: bench): beside hugetlb, top_pad alone cost `render` of
// DamagedHelmet at 512x512 46 MiB of peak memory (239 against 193 MiB) and
// mmap_threshold 11 MiB, with no measured gain in CPU time for one frame
// (docs/performance.md, "Textured models").
// VKPHONG_NO_REEXEC=1 turns it off (to compare).
void reexec_with_malloc_tunables(char** argv, bool frame_loop) {
  if (std::getenv("VKPHONG_NO_REEXEC")) return;
  struct Tunable {
    const char* name;
    const char* value;
    bool frame_loop_only;
  };
  static const Tunable kTunables[] = {{"glibc.malloc.hugetlb", "1", false},
                                      {"glibc.malloc.mmap_threshold", "33554432", true},
                                      {"glibc.malloc.trim_threshold", "1073741824", false},
                                      {"glibc.malloc.top_pad", "67108864", true}};
  const char* current = std::getenv("GLIBC_TUNABLES");
  std::string tunables = current ? current : "";
  bool added = false;
  for (const auto& [name, value, frame_loop_only] : kTunables) {
    if (frame_loop_only && !frame_loop) continue;
    if (tunables.find(name) != std::string::npos) continue;  // the user's own setting wins
    tunables += (tunables.empty() ? "" : ":") + std::string(name) + "=" + value;
    added = true;
  }
  if (!added) return;  // already re-executed (or all set by the user)
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  execv("/proc/self/exe", argv);
  // Not re-executed (no /proc, say): carry on with glibc's defaults.
}

// The subcommands: the dispatch below and the bash completion
// (`vkphong --completion bash`, generated from their option tables) both read it.
struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const vkphong::cli::CommandLine& (*command_line)();
  bool renders;     // re-executes itself with the malloc tunables first
  bool frame_loop;  // and those for drawing frames in a loop
};
const Command kCommands[] = {
    {"render", vkphong::cli::render_command, vkphong::cli::render_command_line, true, false},
    {"diff", vkphong::cli::diff_command, vkphong::cli::diff_command_line, false, false},
    {"regress", vkphong::cli::regress_command, vkphong::cli::regress_command_line, false, false},
    {"info", vkphong::cli::info_command, vkphong::cli::info_command_line, false, false},
    {"bench", vkphong::cli::bench_command, vkphong::cli::bench_command_line, true, true},
};

std::vector<const vkphong::cli::CommandLine*> command_lines() {
  std::vector<const vkphong::cli::CommandLine*> out;
  for (const Command& c : kCommands) out.push_back(&c.command_line());
  return out;
}

// One line, and nothing a terminal would act on (an ESC from a file name).
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return vkphong::terminal_text(s);
}

int run_command(const std::string& command, const std::vector<std::string>& rest, char** argv) {
  for (const Command& c : kCommands) {
    if (command != c.name) continue;
    if (c.renders) reexec_with_malloc_tunables(argv, c.frame_loop);
    return c.run(rest);
  }
  throw vkphong::Error(vkphong::ErrorKind::Usage, "unknown command \"" + command + "\" (see vkphong --help)");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // Temporaries and regress's children are cleaned up on SIGINT/SIGTERM/SIGHUP.
  vkphong::interrupts::install();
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
    if (command == "--version") return vkphong::cli::version_command();
    // Hidden (not in --help): the build writes the installed completion with it.
    if (command == "--completion") {
      if (rest.size() != 1 || rest[0] != "bash") throw vkphong::Error(vkphong::ErrorKind::Usage, "--completion: expected bash");
      std::fputs(vkphong::cli::bash_completion(command_lines()).c_str(), stdout);
      return 0;
    }
    const int status = run_command(command, rest, argv);
    // Held notes and warnings: only a run that did not fail prints them.
    vkphong::cli::print_diagnostics();
    return status;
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
