#include "vk/validation_log.h"

#include "util/error.h"

namespace vkphong::vk {

void ValidationLog::add(std::string message) {
  std::lock_guard<std::mutex> lock(mutex_);
  messages_.push_back(std::move(message));
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

void ValidationLog::require_none() const {
  const auto all = messages();
  if (!all.empty())
    fail(ErrorKind::Device, "Vulkan validation reported " + std::to_string(all.size()) +
                                " message(s), the first: " + all.front());
}

}  // namespace vkphong::vk
