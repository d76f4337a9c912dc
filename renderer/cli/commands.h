// The subcommands. Each returns the process exit status and reports problems
// by throwing vkphong::Error (main turns it into one line).
#pragma once

#include <string>
#include <vector>

namespace vkphong::cli {

int render_command(const std::vector<std::string>& args);
extern const char* const kRenderHelp;
int diff_command(const std::vector<std::string>& args);
extern const char* const kDiffHelp;
int regress_command(const std::vector<std::string>& args);
extern const char* const kRegressHelp;
int info_command(const std::vector<std::string>& args);
extern const char* const kInfoHelp;
int bench_command(const std::vector<std::string>& args);
extern const char* const kBenchHelp;

}  // namespace vkphong::cli
