// vkphong regress's command line: the options, checked, as the run's settings.
#pragma once

#include <string>
#include <vector>

#include "cli/args.h"
#include "regress/manifest.h"
#include "regress/runner.h"

namespace vkphong::cli {

// The arguments with "-j4" spelt "-j 4" (as make spells it), parsed.
Args parse_regress_arguments(const std::vector<std::string>& raw_argv);

// -o, -j, --timeout, --update, --progress, --vkphong as RunOptions (CI=true: no new goldens).
regress::RunOptions run_options_from(const Args& args);

// The cases of `selected` named in --only's comma-separated `list`; Error(Usage)
// for an empty list or a name the manifest does not have.
std::vector<size_t> only_cases(const regress::Manifest& m, const std::vector<size_t>& selected, const std::string& list);

// --merge renders nothing: Error(Usage) for an option that only a run takes.
void refuse_run_options_in_merge(const Args& args);

}  // namespace vkphong::cli
