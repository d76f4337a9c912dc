// The notes and warnings of a run, held until it ends: printed when it
// succeeds, dropped when it fails, so that a failing run says exactly one line
// "vkphong: error: ..." (the one-line contract, docs/robustness.md).
#pragma once

#include <string>

namespace vkphong::cli {

void note(const std::string& text);     // "vkphong: note: text"
void warning(const std::string& text);  // "vkphong: warning: text"
// main, after the command returned: prints what was held, in order.
void print_diagnostics();

}  // namespace vkphong::cli
