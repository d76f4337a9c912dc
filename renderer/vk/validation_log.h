// What the validation layer said during a Context's life, kept beyond it: the
// layer reports the objects still alive when the device is destroyed, so only a
// check after the Context is gone also catches a leak. Hold the log (a shared
// pointer from Context::validation_log()), destroy the Context, then check.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace vkphong::vk {

class ValidationLog {
 public:
  void add(std::string message);
  std::vector<std::string> messages() const;
  // Throws ErrorKind::Device "Vulkan validation reported N message(s), the first: ..." unless empty.
  void require_none() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

}  // namespace vkphong::vk
