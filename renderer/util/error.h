// Errors a user can cause (bad scene, unwritable path, no device) are thrown as
// vkphong::Error and become one line "vkphong: error: <what, where>" at the
// command line. Vulkan calls that must never fail use VK_CHECK (vk/check.h).
#pragma once

#include <stdexcept>
#include <string>

namespace vkphong {

enum class ErrorKind {
  Usage,   // bad command line: exit status 2
  Input,   // the scene or image file is wrong: exit status 1
  Io,      // reading or writing a file failed: exit status 1
  Device,  // no usable Vulkan device or feature: exit status 1
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

[[noreturn]] inline void fail(ErrorKind kind, const std::string& message) { throw Error(kind, message); }

}  // namespace vkphong
