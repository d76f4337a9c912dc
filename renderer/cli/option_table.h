// The command line's one table: each subcommand's options are rows, and the
// parser's spec, the --help option lines, the bash completion and (through
// --help and help2man) the man page are all made from those rows. A new option
// is one row plus the code that reads it. The README's option table is checked
// against render's rows (tests/completion_test.sh).
#pragma once

#include <string>
#include <vector>

#include "cli/args.h"

namespace vkphong::cli {

// What the completion offers for an option's value (or a command's operands).
enum class Completes {
  Nothing,  // a flag: no value
  Text,     // free text: nothing to offer
  Files,
  Dirs,
  Words,    // one of Option::words
};

struct Option {
  std::vector<std::string> names;  // {"-o", "--output"}: shown and completed
  std::string value;               // the placeholder in --help ("FILE"); empty for a flag
  Completes completes = Completes::Nothing;
  std::vector<std::string> words;  // Completes::Words: the values offered
  // The description, lines split by '\n' (each indented to the help's column).
  // Empty: this row shares the next row's description (a group of rows, e.g.
  // "--warn T, --warn-percent P" listed together).
  std::string help;
  // Accepted but neither shown nor completed (idiff's "-failpercent").
  std::vector<std::string> hidden_names;
  // Non-empty: shown as "--a, --b: as for COMMAND" with its neighbours (the
  // row is a copy of that command's, see Option::as_for_command).
  std::string as_for;
};

// A flag, a value option, a value from a word list: the rows' usual shapes.
Option flag(std::vector<std::string> names, std::string help);
Option valued(std::vector<std::string> names, std::string value, Completes completes, std::string help);
Option choice(std::vector<std::string> names, std::string value, std::vector<std::string> words, std::string help);
// Every command's last row: -h, --help.
Option help_row();
// This row as another command lists it: "--name: as for COMMAND".
Option as_for_command(Option row, const std::string& command);
// The row named `name` in `rows` (a programming error if there is none).
const Option& row_named(const std::vector<Option>& rows, const std::string& name);

struct CommandLine {
  std::string name;      // "render"
  std::string preamble;  // the --help text before the option lines: usage, what it does, "options:"
  size_t column;         // where the option lines' descriptions start
  std::vector<Option> options;
  std::string operands;  // what completes a positional: file extensions "gltf|glb"; empty: any file
};

// The parser's spec: every name, shown or hidden.
OptionSpec option_spec(const CommandLine& command);
// The whole --help text: the preamble, then a line (or lines) per row.
std::string help_text(const CommandLine& command);

}  // namespace vkphong::cli
