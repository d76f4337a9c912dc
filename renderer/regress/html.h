// The static HTML report of a regress run: a summary, then per case (failures
// first) the golden, the new image and the heatmap side by side with the
// figures. Self-contained but for the PNGs it links, by paths relative to the
// output folder the report is written in.
#pragma once

#include <string>
#include <vector>

#include "regress/runner.h"

namespace vkphong::regress {

std::string html_escape(const std::string& s);
// The page: title, a summary counting `outcomes` ("pass", "fail", ...) and
// `note` (e.g. the time taken), then the case sections as given. A pass's
// figures and images are collapsed (<details>).
std::string html_page(const std::string& title, const std::vector<std::string>& outcomes, const std::string& note,
                      const std::vector<std::string>& sections);
std::string html_report(const std::string& title, const std::vector<CaseResult>& results, double seconds);
// The same with `note` in the summary instead of the time taken (regress writes the time and the device there).
std::string html_report(const std::string& title, const std::vector<CaseResult>& results, const std::string& note);

}  // namespace vkphong::regress
