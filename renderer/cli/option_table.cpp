#include "cli/option_table.h"

#include <sstream>
#include <stdexcept>

namespace vkphong::cli {
namespace {

// --help lines are kept within this many columns where a description can start
// on the option's own line; a longer one starts on the next line instead.
constexpr size_t kHelpWidth = 80;

std::vector<std::string> help_lines(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// "-o, --output FILE": the row's names, then its placeholder.
std::string shown_names(const Option& row) {
  std::string s;
  for (const auto& n : row.names) s += (s.empty() ? "" : ", ") + n;
  return row.value.empty() ? s : s + " " + row.value;
}

// Rows [begin, end) that share one description: "  NAMES  description...".
std::string described_group(const std::vector<Option>& rows, size_t begin, size_t end, size_t column) {
  std::string header = "  ";
  for (size_t i = begin; i < end; ++i) header += (i == begin ? "" : ", ") + shown_names(rows[i]);
  std::vector<std::string> lines = help_lines(rows[end - 1].help);
  if (lines.empty()) lines.push_back("");
  const std::string indent(column, ' ');
  std::string s;
  size_t first = 0;
  if (header.size() + 2 <= column) {
    s = header + std::string(column - header.size(), ' ') + lines[0] + "\n";
    first = 1;
  } else if (header.size() + 2 + lines[0].size() <= kHelpWidth) {
    s = header + "  " + lines[0] + "\n";
    first = 1;
  } else {
    s = header + "\n";
  }
  for (size_t i = first; i < lines.size(); ++i) s += indent + lines[i] + "\n";
  return s;
}

// Rows [begin, end) borrowed from another command: "  --a, --b: as for render",
// wrapped at kHelpWidth.
std::string borrowed_group(const std::vector<Option>& rows, size_t begin, size_t end) {
  std::string s, line = " ";
  for (size_t i = begin; i < end; ++i) {
    std::string word = " " + rows[i].names.back() + (i + 1 < end ? "," : ": as for " + rows[i].as_for);
    if (line.size() > 2 && line.size() + word.size() > kHelpWidth) {
      s += line + "\n";
      line = " ";
    }
    line += word;
  }
  return s + line + "\n";
}

}  // namespace

Option flag(std::vector<std::string> names, std::string help) {
  Option o;
  o.names = std::move(names);
  o.help = std::move(help);
  return o;
}

Option help_row() { return flag({"-h", "--help"}, "this text"); }

Option valued(std::vector<std::string> names, std::string value, Completes completes, std::string help) {
  Option o = flag(std::move(names), std::move(help));
  o.value = std::move(value);
  o.completes = completes;
  return o;
}

Option choice(std::vector<std::string> names, std::string value, std::vector<std::string> words, std::string help) {
  Option o = valued(std::move(names), std::move(value), Completes::Words, std::move(help));
  o.words = std::move(words);
  return o;
}

Option as_for_command(Option row, const std::string& command) {
  row.as_for = command;
  return row;
}

const Option& row_named(const std::vector<Option>& rows, const std::string& name) {
  for (const Option& o : rows)
    for (const auto& n : o.names)
      if (n == name) return o;
  throw std::logic_error("no option row " + name);
}

OptionSpec option_spec(const CommandLine& command) {
  OptionSpec spec;
  for (const Option& o : command.options) {
    auto& names = o.value.empty() ? spec.flags : spec.with_value;
    names.insert(o.names.begin(), o.names.end());
    names.insert(o.hidden_names.begin(), o.hidden_names.end());
  }
  return spec;
}

std::string help_text(const CommandLine& command) {
  std::string s = command.preamble;
  const std::vector<Option>& rows = command.options;
  for (size_t begin = 0; begin < rows.size();) {
    size_t end = begin + 1;
    if (!rows[begin].as_for.empty()) {
      while (end < rows.size() && rows[end].as_for == rows[begin].as_for) ++end;
      s += borrowed_group(rows, begin, end);
    } else {
      while (rows[end - 1].help.empty() && end < rows.size()) ++end;  // a group shares its last row's description
      s += described_group(rows, begin, end, command.column);
    }
    begin = end;
  }
  return s;
}

}  // namespace vkphong::cli
