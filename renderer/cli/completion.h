// Bash completion generated from the --help texts themselves, so the two
// cannot drift: `vkphong --completion bash` prints the script the build
// installs as share/bash-completion/completions/vkphong.
#pragma once

#include <string>
#include <vector>

namespace vkphong::cli {

struct CommandHelp {
  std::string name;  // "render"
  const char* help;  // its --help text
};

// One option of a --help text's option lines ("  -o, --output FILE   ...").
struct HelpOption {
  std::string name;                  // "-o", "--output"
  std::string placeholder;           // "FILE"; empty for a flag
  std::vector<std::string> choices;  // "flat | gouraud | ..." at the start of the description
};

// The options of every line that starts with "  -" in `help`; "--a, --b: as for
// COMMAND" takes those options' specs from `others`.
std::vector<HelpOption> help_options(const std::string& help, const std::vector<CommandHelp>& others = {});

// The bash completion script for `vkphong COMMAND ...`.
std::string bash_completion(const std::vector<CommandHelp>& commands);

}  // namespace vkphong::cli
