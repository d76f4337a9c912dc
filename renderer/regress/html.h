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
std::string html_report(const std::string& title, const std::vector<CaseResult>& results, double seconds);

}  // namespace vkphong::regress
