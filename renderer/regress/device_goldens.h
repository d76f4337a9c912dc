// Goldens per device: a case may keep, beside its golden NAME.exr, goldens
// for one driver (NAME@DRIVER.exr) and for one driver version
// (NAME@DRIVER@VERSION.exr). A run looks them up for the device it renders
// on, most specific first, and falls back to the plain golden only when the
// manifest's "golden_device" says that golden is this driver's (or declares
// nothing): it never compares with another renderer's golden unsaid.
// Format and the fallback order: docs/regression.md, "Goldens per device".
#pragma once

#include <string>

namespace vkphong::regress {

// The device a run renders on, as far as goldens care: the driver and its version.
struct DeviceKey {
  std::string driver;   // VkPhysicalDeviceDriverProperties::driverName as a slug: "llvmpipe", "radv", "nvidia"
  std::string version;  // driverInfo as a slug: "mesa-22.3.6-llvm-15.0.6"; may be empty
  int driver_id = 0;    // VkDriverId (13: Mesa's llvmpipe); 0 unknown or simulated
  std::string device_name;  // VkPhysicalDeviceProperties::deviceName, for the report only
  std::string source;       // "probed", "VKPHONG_REGRESS_DEVICE" (simulated, for tests) or "none"
  std::string note;         // why there is none (the probe's error)
  bool known() const { return !driver.empty(); }
  // "llvmpipe@mesa-22.3.6-llvm-15.0.6", "llvmpipe" without a version, "" unknown.
  std::string text() const;
};

// Lower case, runs of anything but [a-z0-9.] as one '-', no '-' at either end, at most 64 bytes.
std::string device_slug(const std::string& s);

// "DRIVER" or "DRIVER@VERSION" (VKPHONG_REGRESS_DEVICE's form), each part a
// slug already; Error(Usage) naming `what` otherwise.
DeviceKey parse_device_key(const std::string& text, const std::string& what);

// Which golden a case was compared with, and why.
enum class GoldenLevel {
  Version,  // NAME@DRIVER@VERSION.exr: this driver at this version
  Driver,   // NAME@DRIVER.exr: this driver, any version
  Plain,    // NAME.exr: the manifest's golden_device is this driver, or undeclared
  None,     // none for this device: the case is missing (--update writes the path chosen)
};
const char* to_string(GoldenLevel l);

struct GoldenChoice {
  GoldenLevel level = GoldenLevel::Plain;
  std::string device;            // DeviceKey::text() of the run ("" unknown)
  std::string plain;             // the manifest's golden (resolved): the fallback's name
  std::string plain_as_written;
  std::string why;               // one clause for the report: "this driver's golden (llvmpipe)"
};

// NAME@DRIVER.exr for `golden` NAME.exr (any folder; a golden without
// ".exr" gets "@DRIVER" appended): the same folder, the key before the extension.
std::string device_golden_path(const std::string& golden, const std::string& key);

// The golden a case reads (and --update writes) on `device`: the first of
// NAME@DRIVER@VERSION.exr, NAME@DRIVER.exr that exists, else NAME.exr when
// `golden_device` is empty or the device's driver, else (another renderer's
// golden) NAME@DRIVER.exr, missing. `exists` is asked about resolved paths.
// Without a known device: the plain golden.
struct ChosenGolden {
  std::string path, as_written;
  GoldenChoice choice;
};
ChosenGolden choose_golden(const std::string& golden, const std::string& golden_as_written, const DeviceKey& device,
                           const std::string& golden_device, bool (*exists)(const std::string&));

// Whether `file` (a path in the plain golden's folder) is a per-device golden of `golden`.
bool is_device_golden_of(const std::string& file, const std::string& golden);

}  // namespace vkphong::regress
