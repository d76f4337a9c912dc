#include "cli/args.h"

#include <cmath>

#include "util/error.h"
#include "util/parse.h"

namespace vkphong::cli {

Args::Args(const std::vector<std::string>& argv, const OptionSpec& spec) {
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (a.size() < 2 || a[0] != '-' || a == "--") {
      if (a == "--") {
        positionals_.insert(positionals_.end(), argv.begin() + long(i) + 1, argv.end());
        break;
      }
      positionals_.push_back(a);
      continue;
    }
    std::string name = a, inline_value;
    bool has_inline = false;
    if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
      has_inline = true;
    }
    const bool known = spec.flags.count(name) || spec.with_value.count(name);
    if (known && (flags_.count(name) || values_.count(name)))
      fail(ErrorKind::Usage, name + " is given twice (each option at most once)");
    if (spec.flags.count(name)) {
      if (has_inline) fail(ErrorKind::Usage, name + " takes no value");
      flags_.insert(name);
    } else if (spec.with_value.count(name)) {
      if (has_inline) {
        values_[name] = inline_value;
      } else {
        if (i + 1 >= argv.size()) fail(ErrorKind::Usage, name + " needs a value");
        values_[name] = argv[++i];
      }
    } else {
      fail(ErrorKind::Usage, "unknown option " + name);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> Args::value(const std::string& name, const std::string& alias) const {
  auto a = value(name), b = value(alias);
  if (a && b) fail(ErrorKind::Usage, name + " and " + alias + " are the same option, given twice");
  return a ? a : b;
}

std::optional<int> Args::integer(const std::string& name, int min, int max) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  const auto n = parse_integer(*v);
  if (!n || *n < min || *n > max)
    fail(ErrorKind::Usage, name + " " + *v + ": expected an integer from " + std::to_string(min) + " to " +
                               std::to_string(max));
  return int(*n);
}

std::optional<double> Args::real(const std::string& name) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  const auto d = parse_real(*v);
  if (!d || !std::isfinite(*d)) fail(ErrorKind::Usage, name + " " + *v + ": expected a number");
  return *d;
}

std::optional<std::pair<int, int>> Args::size(const std::string& name, int max) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  auto x = v->find('x');
  auto parse = [&](const std::string& s) {
    const auto n = parse_integer(s);
    if (!n || *n < 1 || *n > max)
      fail(ErrorKind::Usage, name + " " + *v + ": expected WxH with each from 1 to " + std::to_string(max));
    return int(*n);
  };
  if (x == std::string::npos) fail(ErrorKind::Usage, name + " " + *v + ": expected WxH, e.g. 1024x768");
  return std::make_pair(parse(v->substr(0, x)), parse(v->substr(x + 1)));
}

}  // namespace vkphong::cli
