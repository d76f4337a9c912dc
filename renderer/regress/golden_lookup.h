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

// Each case's golden for `device` (device_goldens.h choose_golden): its
// golden and golden_as_written become the chosen file, golden_choice says
// which and why (plain keeps the manifest's).
void choose_goldens(Manifest& m, const DeviceKey& device);

// The EXR files in the folders of the manifest's goldens that no case names
// (sorted): left over from renamed or removed cases. A case's per-device
// goldens (NAME@...exr, any device's) count as named. Only those folders are
// looked at, not below them.
std::vector<std::string> unused_goldens(const Manifest& m);

}  // namespace vkphong::regress
