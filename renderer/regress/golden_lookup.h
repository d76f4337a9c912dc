// Which goldens a run may write and which ones it no longer reads.
#pragma once

#include <string>
#include <vector>

#include "regress/manifest.h"

namespace vkphong::regress {

// CI=true (GitHub Actions, GitLab, CircleCI, Travis, Buildkite all set it):
// a missing golden is a failure even with --update, and is never written (a
// golden born on a CI runner would pass its own first run unseen).
bool in_ci();

// The EXR files in the folders of the manifest's goldens that no case names
// (sorted): left over from renamed or removed cases. Only those folders are
// looked at, not below them.
std::vector<std::string> unused_goldens(const Manifest& m);

}  // namespace vkphong::regress
