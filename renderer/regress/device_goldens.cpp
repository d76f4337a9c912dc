#include "regress/device_goldens.h"

#include <filesystem>

#include "util/error.h"

namespace vkphong::regress {

namespace fs = std::filesystem;

std::string DeviceKey::text() const {
  if (driver.empty()) return "";
  return version.empty() ? driver : driver + "@" + version;
}

std::string device_slug(const std::string& s) {
  std::string out;
  bool gap = false;
  for (unsigned char ch : s) {
    const char c = char(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.') {
      if (gap && !out.empty()) out += '-';
      out += c;
      gap = false;
    } else {
      gap = true;
    }
    if (out.size() >= 64) break;
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out;
}

DeviceKey parse_device_key(const std::string& text, const std::string& what) {
  DeviceKey k;
  const size_t at = text.find('@');
  k.driver = text.substr(0, at);
  k.version = at == std::string::npos ? "" : text.substr(at + 1);
  auto slug = [](const std::string& s) { return !s.empty() && device_slug(s) == s; };
  if (!slug(k.driver) || (at != std::string::npos && !slug(k.version)))
    fail(ErrorKind::Usage, what + " \"" + text + "\": expected DRIVER or DRIVER@VERSION, each of [a-z0-9.-] (e.g. llvmpipe@mesa-22.3.6)");
  return k;
}

const char* to_string(GoldenLevel l) {
  switch (l) {
    case GoldenLevel::Version: return "version";
    case GoldenLevel::Driver: return "driver";
    case GoldenLevel::Plain: return "plain";
    case GoldenLevel::None: return "none";
  }
  return "?";
}

std::string device_golden_path(const std::string& golden, const std::string& key) {
  const fs::path p(golden);
  const bool exr = p.extension() == ".exr";
  const std::string name = (exr ? p.stem().string() : p.filename().string()) + "@" + key + (exr ? ".exr" : "");
  return (p.parent_path() / name).string();
}

ChosenGolden choose_golden(const std::string& golden, const std::string& golden_as_written, const DeviceKey& device,
                           const std::string& golden_device, bool (*exists)(const std::string&)) {
  ChosenGolden c{golden, golden_as_written, {}};
  c.choice.device = device.text();
  c.choice.plain = golden;
  c.choice.plain_as_written = golden_as_written;
  if (!device.known()) {
    c.choice.why = "the plain golden (the device is not known: " + device.note + ")";
    return c;
  }
  const auto pick = [&](GoldenLevel level, const std::string& key, const std::string& why) {
    c.path = device_golden_path(golden, key);
    c.as_written = device_golden_path(golden_as_written, key);
    c.choice.level = level;
    c.choice.why = why;
  };
  if (!device.version.empty() && exists(device_golden_path(golden, device.text()))) {
    pick(GoldenLevel::Version, device.text(), "this driver version's golden (" + device.text() + ")");
  } else if (exists(device_golden_path(golden, device.driver))) {
    pick(GoldenLevel::Driver, device.driver,
         "this driver's golden (" + device.driver + (device.version.empty() ? "" : ", any version") + ")");
  } else if (golden_device.empty()) {
    c.choice.why = "the plain golden (no golden for " + device.driver + "; the manifest declares no golden_device)";
  } else if (golden_device == device.driver) {
    c.choice.why = "the plain golden, " + golden_device + "'s (the manifest's golden_device)";
  } else {
    pick(GoldenLevel::None, device.driver,
         "none for " + device.driver + ": the plain golden " + golden_as_written + " is " + golden_device +
             "'s (golden_device), another renderer's, so it is not compared");
  }
  return c;
}

bool is_device_golden_of(const std::string& file, const std::string& golden) {
  const fs::path f = fs::path(file).lexically_normal(), g = fs::path(golden).lexically_normal();
  if (f.parent_path() != g.parent_path()) return false;
  const bool exr = g.extension() == ".exr";
  const std::string prefix = (exr ? g.stem().string() : g.filename().string()) + "@";
  const std::string name = f.filename().string();
  if (name.rfind(prefix, 0) != 0 || name.size() <= prefix.size()) return false;
  return !exr || (f.extension() == ".exr" && name.size() > prefix.size() + 4);
}

}  // namespace vkphong::regress
