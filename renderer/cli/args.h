// A small command-line parser: "--name value", "--name=value", flags, and
// positionals. Unknown options, missing values and an option given twice are
// usage errors (exit 2).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace vkphong::cli {

struct OptionSpec {
  std::set<std::string> with_value;  // e.g. "-o", "--size"
  std::set<std::string> flags;       // e.g. "--half", "--help"
};

class Args {
 public:
  Args(const std::vector<std::string>& argv, const OptionSpec& spec);

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;
  // The value of an option spelt two ways (-o, --output); both given is a usage error.
  std::optional<std::string> value(const std::string& name, const std::string& alias) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

  // Typed readers that fail with a usage error naming the option.
  std::optional<int> integer(const std::string& name, int min, int max) const;
  std::optional<double> real(const std::string& name) const;
  // "WxH", each 1..max.
  std::optional<std::pair<int, int>> size(const std::string& name, int max) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positionals_;
};

}  // namespace vkphong::cli
