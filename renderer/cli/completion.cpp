#include "cli/completion.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace vkphong::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

// "phong (R.V) | blinn (N.H), for every ..." -> {phong, blinn}: the words of a
// leading "a | b | c" list, parenthesised remarks dropped.
std::vector<std::string> leading_choices(std::string description) {
  description = std::regex_replace(description, std::regex(R"( *\([^)]*\))"), "");
  std::smatch m;
  static const std::regex list(R"(^([A-Za-z0-9][A-Za-z0-9.-]*)((?: \| [A-Za-z0-9][A-Za-z0-9.-]*)+))");
  if (!std::regex_search(description, m, list)) return {};
  std::vector<std::string> out{m[1].str()};
  static const std::regex word(R"(\| ([A-Za-z0-9][A-Za-z0-9.-]*))");
  const std::string rest = m[2].str();
  for (std::sregex_iterator it(rest.begin(), rest.end(), word), end; it != end; ++it) out.push_back((*it)[1].str());
  return out;
}

const HelpOption* find_option(const std::vector<HelpOption>& options, const std::string& name) {
  for (const auto& o : options)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace

std::vector<HelpOption> help_options(const std::string& help, const std::vector<CommandHelp>& others) {
  const std::vector<std::string> lines = lines_of(help);
  std::vector<HelpOption> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("  -", 0) != 0) continue;
    // The names, then two or more spaces, then the description (which may go
    // on in the following, further indented lines).
    std::string names = line.substr(2), description;
    if (auto gap = names.find("  "); gap != std::string::npos) {
      description = trim(names.substr(gap));
      names = names.substr(0, gap);
    } else if (auto colon = names.find(": "); colon != std::string::npos) {
      description = trim(names.substr(colon + 1));
      names = names.substr(0, colon);
    }
    for (size_t j = i + 1; j < lines.size() && lines[j].find_first_not_of(' ') > 4 && !trim(lines[j]).empty(); ++j)
      description += " " + trim(lines[j]);
    // "as for COMMAND": the other command's specs of these names.
    const std::vector<HelpOption>* borrowed = nullptr;
    std::vector<HelpOption> other_options;
    std::smatch m;
    if (std::regex_search(description, m, std::regex(R"(^as for (\w+))"))) {
      for (const auto& c : others)
        if (c.name == m[1].str()) other_options = help_options(c.help), borrowed = &other_options;
    }
    std::vector<HelpOption> group;
    std::istringstream entries(names);
    for (std::string entry; std::getline(entries, entry, ',');) {
      entry = trim(entry);
      if (entry.empty() || entry[0] != '-') continue;
      HelpOption o;
      const auto space = entry.find(' ');
      o.name = entry.substr(0, space);
      if (space != std::string::npos) o.placeholder = trim(entry.substr(space + 1));
      if (borrowed)
        if (const HelpOption* b = find_option(*borrowed, o.name)) o = *b;
      group.push_back(o);
    }
    // "-o, --output FILE": the short spelling takes the long one's value.
    for (size_t k = 0; k + 1 < group.size(); ++k)
      if (group[k].placeholder.empty() && group[k].name.size() == 2 && !borrowed)
        group[k].placeholder = group[k + 1].placeholder;
    const std::vector<std::string> choices = leading_choices(description);
    for (auto& o : group) {
      if (!o.placeholder.empty() && o.choices.empty() && !borrowed) o.choices = choices;
      out.push_back(o);
    }
  }
  return out;
}

namespace {

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// What completes a value with this placeholder: "files", "dirs" or "" (free text).
std::string value_kind(const std::string& placeholder) {
  if (placeholder.find("DIR") != std::string::npos) return "dirs";
  if (placeholder.find("FILE") != std::string::npos || placeholder == "BIN" ||
      std::regex_search(placeholder, std::regex(R"(\.[a-z]+$)")))
    return "files";
  return "";
}

// The file extensions of the usage line's operands ("SCENE.gltf|SCENE.glb" -> "gltf|glb").
std::string operand_extensions(const std::string& help, const std::string& command) {
  const std::string usage = lines_of(help).empty() ? "" : lines_of(help)[0];
  std::vector<std::string> exts;
  static const std::regex ext(R"([A-Z]\.([a-z]+)\b)");
  const auto at = usage.find(command);
  std::string operands = at == std::string::npos ? usage : usage.substr(at + command.size());
  operands = operands.substr(0, std::min(operands.find(" -"), operands.find(" [")));  // not the options' values
  for (std::sregex_iterator it(operands.begin(), operands.end(), ext), end; it != end; ++it) {
    const std::string e = (*it)[1].str();
    bool seen = false;
    for (const auto& x : exts) seen = seen || x == e;
    if (!seen) exts.push_back(e);
  }
  std::string s;
  for (const auto& e : exts) s += (s.empty() ? "" : "|") + e;
  return s;
}

}  // namespace

std::string bash_completion(const std::vector<CommandHelp>& commands) {
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.name);
  std::string s =
      "# bash completion for vkphong                              -*- shell-script -*-\n"
      "# Generated by `vkphong --completion bash` from vkphong's --help texts: do not edit.\n"
      "\n"
      "_vkphong_files()\n"
      "{\n"
      "    # bash-completion's _filedir where it is loaded; plain compgen elsewhere.\n"
      "    if declare -F _filedir >/dev/null; then _filedir \"$@\"; return; fi\n"
      "    if [[ $1 == -d ]]; then COMPREPLY=($(compgen -d -- \"$cur\")); else COMPREPLY=($(compgen -f -- \"$cur\")); fi\n"
      "}\n"
      "\n"
      "_vkphong()\n"
      "{\n"
      "    local cur prev words cword\n"
      "    if declare -F _init_completion >/dev/null; then\n"
      "        _init_completion || return\n"
      "    else\n"
      "        words=(\"${COMP_WORDS[@]}\") cword=$COMP_CWORD\n"
      "        cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
      "    fi\n"
      "    local command=\"\" i\n"
      "    for ((i = 1; i < cword; i++)); do\n"
      "        [[ ${words[i]} != -* ]] && { command=${words[i]}; break; }\n"
      "    done\n"
      "    if [[ -z $command ]]; then\n"
      "        COMPREPLY=($(compgen -W \"" + join(names) + " --help --version\" -- \"$cur\"))\n"
      "        return\n"
      "    fi\n"
      "    case $command in\n";
  for (const auto& c : commands) {
    const std::vector<HelpOption> options = help_options(c.help, commands);
    std::vector<std::string> all, files, dirs, free_text;
    s += "        " + c.name + ")\n            case $prev in\n";
    for (const auto& o : options) {
      all.push_back(o.name);
      if (o.placeholder.empty()) continue;
      if (!o.choices.empty()) {
        s += "                " + o.name + ") COMPREPLY=($(compgen -W \"" + join(o.choices) + "\" -- \"$cur\")); return ;;\n";
        continue;
      }
      const std::string kind = value_kind(o.placeholder);
      (kind == "files" ? files : kind == "dirs" ? dirs : free_text).push_back(o.name);
    }
    auto alternatives = [](const std::vector<std::string>& v) {
      std::string a;
      for (const auto& x : v) a += (a.empty() ? "" : "|") + x;
      return a;
    };
    if (!files.empty()) s += "                " + alternatives(files) + ") _vkphong_files; return ;;\n";
    if (!dirs.empty()) s += "                " + alternatives(dirs) + ") _vkphong_files -d; return ;;\n";
    if (!free_text.empty()) s += "                " + alternatives(free_text) + ") return ;;\n";
    s += "            esac\n";
    s += "            if [[ $cur == -* ]]; then\n                COMPREPLY=($(compgen -W \"" + join(all) +
         "\" -- \"$cur\"))\n                return\n            fi\n";
    const std::string exts = operand_extensions(c.help, c.name);
    s += "            _vkphong_files" + (exts.empty() ? std::string() : " '" + exts + "'") + "\n            ;;\n";
  }
  s += "    esac\n} &&\n    complete -F _vkphong vkphong\n\n# ex: filetype=sh\n";
  return s;
}

}  // namespace vkphong::cli
