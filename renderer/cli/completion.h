// Bash completion generated from the commands' option tables (cli/option_table.h),
// the same rows the parser and --help are made from, so the three cannot drift:
// `vkphong --completion bash` prints the script the build installs as
// share/bash-completion/completions/vkphong.
#pragma once

#include <string>
#include <vector>

#include "cli/option_table.h"

namespace vkphong::cli {

// The bash completion script for `vkphong COMMAND ...`.
std::string bash_completion(const std::vector<const CommandLine*>& commands);

}  // namespace vkphong::cli
