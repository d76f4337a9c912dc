#include "cli/regress_arguments.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "cli/commands.h"
#include "regress/golden_lookup.h"
#include "util/error.h"
#include "util/parse.h"

namespace vkphong::cli {

namespace {

using namespace vkphong::regress;

int parse_int(const std::string& s, const std::string& what, long long min, long long max) {
  const auto v = parse_integer(s);
  if (!v) fail(ErrorKind::Usage, what + " " + s + ": expected an integer");
  if (*v < min || *v > max)
    fail(ErrorKind::Usage, what + " " + s + ": expected " + std::to_string(min) + " to " + std::to_string(max));
  return int(*v);
}

std::string self_binary() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) fail(ErrorKind::Io, "cannot find the vkphong binary (/proc/self/exe); pass --vkphong BIN");
  return p.string();
}


}  // namespace

Args parse_regress_arguments(const std::vector<std::string>& raw_argv) {
  std::vector<std::string> argv;
  for (const auto& a : raw_argv) {
    if (a.size() > 2 && a.rfind("-j", 0) == 0 && a.find_first_not_of("0123456789", 2) == std::string::npos) {
      argv.push_back("-j");
      argv.push_back(a.substr(2));
    } else {
      argv.push_back(a);
    }
  }
  return Args(argv, option_spec(regress_command_line()));
}

RunOptions run_options_from(const Args& args) {
  RunOptions run;
  run.out_dir = args.value("-o", "--out").value_or("regress-out");
  if (run.out_dir.empty()) fail(ErrorKind::Usage, "-o: empty folder name");
  auto jobs = args.value("-j", "--jobs");
  run.jobs = jobs ? parse_int(*jobs, "--jobs", 1, 1024) : 1;
  if (auto t = args.value("--timeout")) {
    const auto seconds = parse_real(*t);
    if (!seconds || !(*seconds > 0) || *seconds > 86400)
      fail(ErrorKind::Usage, "--timeout " + *t + ": expected seconds, a number > 0 and at most 86400");
    run.timeout_seconds = *seconds;
  }
  run.update = args.flag("--update");
  run.no_new_goldens = in_ci();  // CI=true: a missing golden fails, never written
  run.progress = args.flag("--progress") || (!args.flag("--no-progress") && isatty(2));
  run.vkphong = args.value("--vkphong").value_or(self_binary());
  return run;
}

std::vector<size_t> only_cases(const Manifest& m, const std::vector<size_t>& selected, const std::string& list) {
  // An empty list (a CI variable that was not set) would run nothing and pass.
  if (list.find_first_not_of(", ") == std::string::npos)
    fail(ErrorKind::Usage, "--only '" + list + "': no case names (to run every case, leave --only out)");
  std::vector<std::string> names;
  for (size_t p = 0; p <= list.size();) {
    const size_t q = std::min(list.find(',', p), list.size());
    if (q > p) names.push_back(list.substr(p, q - p));
    p = q + 1;
  }
  for (const auto& n : names)
    if (std::none_of(m.cases.begin(), m.cases.end(), [&](const Case& c) { return c.name == n; }))
      fail(ErrorKind::Usage, "--only: no case named " + n + " in " + m.path);
  std::vector<size_t> kept;
  for (size_t i : selected)
    if (std::find(names.begin(), names.end(), m.cases[i].name) != names.end()) kept.push_back(i);
  return kept;
}

void refuse_run_options_in_merge(const Args& args) {
  // Every option of the table but --merge itself and --help runs cases.
  for (const Option& o : regress_command_line().options)
    for (const std::string& name : o.names) {
      if (name == "--merge" || name == "-h" || name == "--help") continue;
      if (o.value.empty() ? args.flag(name) : bool(args.value(name)))
        fail(ErrorKind::Usage, "--merge renders nothing: " + name + " does not apply");
    }
}

}  // namespace vkphong::cli
