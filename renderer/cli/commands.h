// The subcommands. Each returns the process exit status and reports problems
// by throwing vkphong::Error (main turns it into one line).
#pragma once

#include <string>
#include <vector>

#include "cli/option_table.h"

namespace vkphong::cli {

int render_command(const std::vector<std::string>& args);
const CommandLine& render_command_line();  // its options and --help
int diff_command(const std::vector<std::string>& args);
const CommandLine& diff_command_line();  // its options and --help
int regress_command(const std::vector<std::string>& args);
const CommandLine& regress_command_line();  // its options and --help
int info_command(const std::vector<std::string>& args);
const CommandLine& info_command_line();  // its options and --help
int bench_command(const std::vector<std::string>& args);
const CommandLine& bench_command_line();  // its options and --help

}  // namespace vkphong::cli
