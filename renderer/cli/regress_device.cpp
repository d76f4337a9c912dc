#include "cli/regress_device.h"

#include <array>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "vk/context.h"

namespace vkphong::cli {
namespace {

// vk::Context sets these for its process when they are unset (the lavapipe
// manifest, Mesa's banner); the probe must leave the renders' environment as it was.
class KeptEnvironment {
 public:
  KeptEnvironment() {
    for (size_t i = 0; i < kNames.size(); ++i)
      if (const char* v = std::getenv(kNames[i])) saved_[i] = v;
  }
  ~KeptEnvironment() {
    for (size_t i = 0; i < kNames.size(); ++i) {
      if (saved_[i]) setenv(kNames[i], saved_[i]->c_str(), 1);
      else unsetenv(kNames[i]);
    }
  }
  KeptEnvironment(const KeptEnvironment&) = delete;
  KeptEnvironment& operator=(const KeptEnvironment&) = delete;

 private:
  static constexpr std::array<const char*, 2> kNames = {"VK_DRIVER_FILES", "MESA_VK_IGNORE_CONFORMANCE_WARNING"};
  std::array<std::optional<std::string>, 2> saved_;
};

// Holds SIGINT, SIGTERM and SIGHUP on this thread while the probe's Vulkan
// context lives. The threads the driver starts inherit the mask, so a signal
// is never handled on one of them while this thread goes on to start renders
// (util/interrupts.h: the handler must run where regress's own bookkeeping is);
// one that arrives meanwhile stays pending and is handled here when the mask is
// restored, before any render exists.
class HeldSignals {
 public:
  HeldSignals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &set, &saved_);
  }
  ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t saved_;
};

regress::DeviceKey probed_key() {
  regress::DeviceKey key;
  const KeptEnvironment kept;
  const HeldSignals held;
  try {
    vk::ContextOptions options;
    options.validation = false;
    const vk::Context context(options);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(context.physical_device(), &props);
    key.driver = regress::device_slug(driver.driverName);
    if (key.driver.empty()) key.driver = "driver" + std::to_string(int(driver.driverID));
    key.version = regress::device_slug(driver.driverInfo);
    key.driver_id = int(driver.driverID);
    key.device_name = context.device_name();
    key.source = "probed";
  } catch (const std::exception& e) {
    key = {};
    key.source = "none";
    key.note = e.what();
  }
  return key;
}

}  // namespace

regress::DeviceKey regress_device_key() {
  if (const char* simulated = std::getenv("VKPHONG_REGRESS_DEVICE"); simulated && *simulated) {
    regress::DeviceKey key = regress::parse_device_key(simulated, "VKPHONG_REGRESS_DEVICE");
    key.source = "VKPHONG_REGRESS_DEVICE";
    key.device_name = "simulated";
    return key;
  }
  return probed_key();
}

}  // namespace vkphong::cli
