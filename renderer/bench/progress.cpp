#include "bench/progress.h"

#include <unistd.h>

#include <cstdio>

namespace vkphong::bench {

BenchProgress::BenchProgress(bool enabled, size_t total) : enabled_(enabled), tty_(isatty(2)), total_(total) {}

void BenchProgress::step(const std::string& label, ShadingModel model, int width, int height, const std::string& sweep) {
  ++done_;
  if (enabled_)
    std::fprintf(stderr, "%sbench: [%zu/%zu] %s %s %dx%d%s%s%s", tty_ ? "\r\033[K" : "", done_, total_, label.c_str(),
                 to_string(model), width, height, sweep.empty() ? "" : " ", sweep.c_str(), tty_ ? "" : "\n");
}

void BenchProgress::finish() const {
  if (enabled_ && tty_) std::fputs("\n", stderr);
}

}  // namespace vkphong::bench
