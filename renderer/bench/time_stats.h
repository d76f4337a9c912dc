// Median, min and max of a run's frame times.
#pragma once

#include <vector>

namespace vkphong::bench {

struct TimeStats { double median = 0, min = 0, max = 0; };
TimeStats summarize(std::vector<double> values);

}  // namespace vkphong::bench
